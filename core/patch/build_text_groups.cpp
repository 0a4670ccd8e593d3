// The glyph groups of a text built on all cores (see build_text.h and docs/ARCHITECTURE.md,
// "Glyphs on both cores"): glyphs are independent once placed (paper §3.3 builds each
// glyph's region on its own faces), so groups that share no face are cut, offset and
// checked in parallel and their patches merged in group order.
#include "core/patch/build_text.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <exception>
#include <string>

#include "core/base/errors.h"
#include "core/base/index_map.h"
#include "core/patch/build_groups_ahead.h"
#include "core/patch/check_patch.h"
#include "core/patch/glyph_groups.h"
#include "core/patch/merge_patches.h"

namespace geotext {
namespace {

bool is_cancelled(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const Cancelled&) {
    return true;
  } catch (...) {
    return false;
  }
}

// True when no base face is replaced by two groups (a group encloses faces another cuts).
bool replace_apart(const std::vector<GroupBuild>& builds) {
  std::vector<int> all;
  for (const GroupBuild& b : builds) all.insert(all.end(), b.patch.replaced_faces.begin(), b.patch.replaced_faces.end());
  std::sort(all.begin(), all.end());
  return std::adjacent_find(all.begin(), all.end()) == all.end();
}

// The base vertices two groups touch: corners of faces one replaces, or base vertices its
// patch uses, claimed by another group too. An edge or vertex fan of the merged patch at no
// such vertex has the same faces around it as in its own group's patch (another group's
// faces, patch or replaced, all lie at vertices that group touches), so where every group's
// patch was sound only the elements at these vertices need checking again.
IndexMap touched_by_two(const Mesh& mesh, const std::vector<GroupBuild>& builds) {
  // Sized for every replaced face's corners: the base vertices a patch names are among them.
  size_t corners = 0;
  for (const GroupBuild& b : builds) corners += 3 * b.patch.replaced_faces.size();
  IndexMap owner(corners), shared;  // base vertex -> first group touching it; shared: the ones a second touches
  for (size_t i = 0; i < builds.size(); ++i) {
    const TextPatch& p = builds[i].patch;
    auto claim = [&](int v) {
      const auto [at, fresh] = owner.emplace(v, static_cast<int>(i));
      if (!fresh && *at != static_cast<int>(i)) shared.emplace(v, 0);
    };
    for (int f : p.replaced_faces)
      for (int v : face_corners(mesh, OpenMesh::FaceHandle(f))) claim(v);
    for (const auto& t : p.faces)
      for (int v : t)
        if (v < p.base_vertex_count) claim(v);
  }
  return shared;
}

// The groups' reports as one: counts, areas and times add up, warnings follow group order;
// the topology is the merged patch's own (checked again only where groups touch, when each
// group's was sound), and so is the volume.
BuildReport merge_reports(const Mesh& mesh, const std::vector<GroupBuild>& builds, const TextPatch& patch,
                          const BuildOptions& opt) {
  BuildReport r;
  r.glyph_groups = static_cast<int>(builds.size());
  r.self_intersections = opt.check_self_intersections ? 0 : -1;
  std::vector<std::string> fields;
  bool any_text_part = false;
  for (const GroupBuild& b : builds) {
    const BuildReport& g = b.report;
    r.ms_cut += g.ms_cut, r.ms_label += g.ms_label, r.ms_offset += g.ms_offset;
    r.ms_checks += g.ms_checks, r.ms_self_intersection += g.ms_self_intersection;
    r.contours += g.contours, r.contour_points += g.contour_points;
    r.faces_cut += g.faces_cut, r.fast_path_faces += g.fast_path_faces, r.cdt_faces += g.cdt_faces;
    r.crossing_points += g.crossing_points, r.text_faces += g.text_faces;
    r.enclosed_base_faces += g.enclosed_base_faces, r.v_pair += g.v_pair, r.wall_faces += g.wall_faces;
    r.text_area += g.text_area, r.folded_faces += g.folded_faces;
    r.thickness_checked = r.thickness_checked || g.thickness_checked;
    if (g.text_part_intersections >= 0) {
      r.text_part_intersections = std::max(r.text_part_intersections, 0) + g.text_part_intersections;
      any_text_part = true;
    }
    if (std::find(fields.begin(), fields.end(), g.offset_field) == fields.end()) fields.push_back(g.offset_field);
    for (const std::string& w : g.warnings)
      if (std::find(r.warnings.begin(), r.warnings.end(), w) == r.warnings.end()) r.warnings.push_back(w);
  }
  if (!any_text_part) r.text_part_intersections = -1;
  if (fields.size() == 1) {
    r.offset_field = fields.front();
  } else {  // the groups' fields are mixed as pieces of text would be
    r.offset_field = "per piece (";
    for (size_t i = 0; i < fields.size(); ++i) r.offset_field += (i ? ", " : "") + fields[i];
    r.offset_field += ")";
  }
  bool groups_sound = true;
  for (const GroupBuild& b : builds) groups_sound = groups_sound && b.report.seamless && b.report.manifold;
  const PatchTopology topo = groups_sound ? check_patch_topology_at(mesh, patch, touched_by_two(mesh, builds))
                                          : check_patch_topology(mesh, patch);
  r.seamless = topo.seamless;
  r.manifold = topo.manifold;
  r.valid_solid = opt.check_self_intersections && topo.seamless && topo.manifold;
  r.volume_change = patch_volume_change(mesh, patch);
  count_patch(mesh, patch, opt.text_only, r);
  return r;
}

}  // namespace

TextPatch build_text(const Mesh& mesh, const MeshGeometry& geom, const MappedText& text,
                     const BuildOptions& opt, BuildReport* report, TextPatch* text_part,
                     GroupsAhead* ahead) {
  return build_text(mesh, geom, text.all_contours(), opt, report, &text, text_part, ahead);
}

TextPatch build_text(const Mesh& mesh, const MeshGeometry& geom,
                     const std::vector<const MappedContour*>& contours, const BuildOptions& opt,
                     BuildReport* report, const MappedText* text, TextPatch* text_part,
                     GroupsAhead* ahead) {
  auto together = [&] {
    if (ahead) ahead->drop();  // no group is taken: the whole text gets the cores
    BuildOptions whole = opt;
    whole.cut_checks = true;  // one piece: its checks can have every core
    return build_text_together(mesh, geom, contours, whole, report, text, text_part);
  };
  const std::vector<std::vector<int>> groups = group_glyph_contours(geom, contours);
  if (groups.size() < 2) return together();

  const BuildOptions group_opt = group_build_options(opt);
  std::vector<GroupBuild> builds(groups.size());
  // The groups built while the text was laid out are taken; the others are built here.
  std::vector<GroupBuild*> built_ahead(groups.size(), nullptr);
  std::vector<size_t> todo;
  for (size_t i = 0; i < groups.size(); ++i) {
    std::vector<int> glyphs;
    for (int c : groups[i])
      if (glyphs.empty() || glyphs.back() != contours[c]->glyph) glyphs.push_back(contours[c]->glyph);
    if (ahead && std::is_sorted(glyphs.begin(), glyphs.end()) && glyphs.front() >= 0)
      built_ahead[i] = ahead->claim(glyphs);
    if (!built_ahead[i]) todo.push_back(i);
  }
  // Every group's draft first (cut, labels, the first field's patch), then the checks that
  // finish them, each a task of its own: a core that comes free (from the groups built ahead)
  // takes a whole check rather than waiting for the last group's (docs/ARCHITECTURE.md,
  // "Glyphs on both cores"). The drafts of the groups built ahead that no core has begun are
  // made here too; a claimed build's own task, stolen by a free core, finishes it as well.
  if (ahead) ahead->draft_claimed();
  std::vector<std::vector<const MappedContour*>> own(todo.size());
  tbb::parallel_for(size_t{0}, todo.size(), [&](size_t t) {
    for (int c : groups[todo[t]]) own[t].push_back(contours[c]);
    draft_group(mesh, geom, own[t], group_opt, text, builds[todo[t]]);
  });
  {
    // This thread takes the newest task first and a free core the oldest: the groups built
    // ahead (whose own tasks, older still, a free core may also take) are queued first.
    tbb::task_group finishing;
    if (ahead)
      for (GroupBuild* b : built_ahead)
        if (b) finishing.run([ahead, b] { ahead->finish_claimed(b); });
    for (size_t i : todo)
      finishing.run([&builds, i, want_part = text_part != nullptr] { finish_group(builds[i], want_part); });
    finishing.wait();
  }
  if (ahead) {
    ahead->finish();
    for (size_t i = 0; i < groups.size(); ++i)
      if (built_ahead[i]) builds[i] = std::move(*built_ahead[i]);
  }
  for (const GroupBuild& b : builds)
    if (b.error && is_cancelled(b.error)) std::rethrow_exception(b.error);
  for (const GroupBuild& b : builds) {
    const bool clean = !b.error && b.report.winding_consistent && b.report.text_part_intersections <= 0 &&
                       (!opt.check_self_intersections || b.report.valid_solid);
    if (!clean) return together();
  }
  if (!replace_apart(builds)) return together();

  std::vector<const TextPatch*> patches;
  std::vector<int> group_of_face;
  for (size_t i = 0; i < builds.size(); ++i) {
    patches.push_back(&builds[i].patch);
    group_of_face.insert(group_of_face.end(), builds[i].patch.faces.size(), static_cast<int>(i));
  }
  TextPatch patch = merge_patches(patches);
  // Where the groups meet, and the merged patch's topology: two checks of the same patch,
  // side by side, and beside them whatever the caller does with the patch.
  std::vector<PatchIntersection> meeting;
  BuildReport merged;
  auto meet = [&] {
    if (opt.check_self_intersections) meeting = find_patch_parts_meeting(mesh, patch, group_of_face, opt.cancel);
  };
  auto report_merged = [&] { merged = merge_reports(mesh, builds, patch, opt); };
  auto checks = [&] { tbb::parallel_invoke(meet, report_merged); };
  if (opt.around_group_checks)
    opt.around_group_checks(patch, checks);
  else
    checks();
  if (!meeting.empty()) return together();
  if (opt.check_self_intersections && !merged.valid_solid) return together();
  if (text_part) {  // left untouched, as build_text_together leaves it, when no group made one
    std::vector<const TextPatch*> parts;
    for (const GroupBuild& b : builds)
      if (!b.text_part.faces.empty()) parts.push_back(&b.text_part);
    if (!parts.empty()) *text_part = merge_patches(parts);
  }
  if (report) *report = std::move(merged);
  return patch;
}

}  // namespace geotext
