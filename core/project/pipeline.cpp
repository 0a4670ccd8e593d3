#include "core/project/pipeline.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <optional>
#include <set>
#include <type_traits>
#include <vector>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "core/base/errors.h"
#include "core/base/format_number.h"
#include "core/base/index_map.h"
#include "core/base/timing.h"
#include "core/patch/apply_patch.h"
#include "core/patch/build_groups_ahead.h"
#include "core/patch/build_text.h"
#include "core/patch/check_patch.h"
#include "core/font/shape_text.h"
#include "core/layout/layout_text.h"
#include "core/project/base_check.h"
#include "core/project/check_output.h"
#include "core/patch/merge_patches.h"
#include "core/project/snap_curve_points.h"

namespace geotext {
namespace {

// A cancellation checkpoint (PipelineOptions::cancel), then the progress callback.
void checkpoint(const PipelineOptions& options, PipelineStage stage, size_t item = SIZE_MAX) {
  throw_if_cancelled(options.cancel);
  if (options.on_stage) options.on_stage(stage, item);
}

std::string item_name(size_t i) { return "items[" + std::to_string(i) + "]"; }

// How a message names an item's content: its text in quotes, on one line (its lines joined
// by " / "), or its logo's file name.
std::string item_title(const std::string& text, const std::string& svg) {
  if (!svg.empty()) return "logo " + std::filesystem::path(svg).filename().string();
  std::string t = text;
  for (size_t at; (at = t.find('\n')) != std::string::npos;) t.replace(at, 1, " / ");
  return "\"" + t + "\"";
}

// Checks the numbers layout and build do not check against the mesh itself.
void check_item(const ProjectItem& item, size_t index, double diagonal) {
  const std::string name = item_name(index);
  if (!std::isfinite(item.offset))
    throw InputError(name + ".offset must be a finite number");
  if (std::abs(item.offset) > diagonal)
    throw InputError(name + ".offset " + format_number(item.offset) +
                     " is larger than the mesh's bounding-box diagonal (" + format_number(diagonal) +
                     "); use an offset of a few percent of the text size");
  if (!item.fit && !(item.size > 0.0 && std::isfinite(item.size)))
    throw InputError(name + ".size must be a positive number");
  if (!item.fit && item.size > 10.0 * diagonal)
    throw InputError(name + ".size " + format_number(item.size) + " is more than ten times the mesh's " +
                     "bounding-box diagonal (" + format_number(diagonal) + ")");
  if (item.text.empty() && item.svg.empty())
    throw InputError(name + ".text must not be empty (or give a logo, \"svg\")");
}

// Glyphs whose outlines could not be laid on the surface are bad input: the curve or the
// text must change, so they are refused here rather than built into a broken solid.
void check_mapped(const MappedText& text, size_t index) {
  for (const MappedGlyph& g : text.glyphs) {
    if (g.hit_boundary)
      throw InputError(item_name(index) + ": glyph '" + g.text +
                       "' runs off the mesh boundary; move the curve away from the edge, "
                       "shorten the text or make it smaller");
    if (g.trace_stopped)
      throw InputError(item_name(index) + ": glyph '" + g.text +
                       "' could not be mapped: a straightest geodesic stopped inside the mesh at "
                       "a degenerate (zero-area) face; repair the mesh or move the curve");
    if (g.outline_failed)
      throw InputError(item_name(index) + ": the outline of glyph '" + g.text +
                       "' could not be laid on the surface; move the curve or make the "
                       "text smaller");
  }
}

// The faces under the text must be an ordinary manifold piece of surface: a boundary edge
// there (an open border, or a hole the loader left where it dropped non-manifold faces) or
// a vertex joining several fans would make the solid open or tangled.
void check_region(const PipelineMesh& pm, const TextPatch& patch, size_t index) {
  // A closed base has neither: every edge has two faces, and a vertex of several fans would
  // have a boundary gap between each two (its topology is known once its own check is done).
  if (pm.base_check && pm.base_check->ready() && pm.base_check->result().topology.closed) return;
  const Mesh& mesh = pm.mesh;
  const bool dropped = pm.load.dropped_faces > 0 || pm.load.non_manifold_edges > 0;
  const std::string why_dropped =
      dropped ? " (the mesh file has " + std::to_string(pm.load.non_manifold_edges) +
                    " non-manifold edges; " + std::to_string(pm.load.dropped_faces) +
                    " faces were dropped on loading)"
              : "";
  // Each corner once (in the order of its first face, so the first vertex named is the same),
  // a corner being shared by about six replaced faces.
  IndexMap checked(patch.replaced_faces.size());
  for (int f : patch.replaced_faces) {
    OpenMesh::FaceHandle fh(f);
    for (auto v : mesh.fv_range(fh)) {
      if (!checked.emplace(v.idx(), 0).second) continue;
      // Named only for an error: formatting it for every corner cost more than the checks.
      auto at = [&] {
        const Vec3 p = to_glm(mesh.point(v));
        return "vertex " + std::to_string(v.idx()) + " (" + format_number(p.x) + ", " + format_number(p.y) +
               ", " + format_number(p.z) + ")";
      };
      if (!mesh.is_manifold(v))
        throw TopologyError(item_name(index) + ": the mesh is not manifold under the text: " +
                            at() + " joins several separate fans of faces" + why_dropped +
                            "; repair the mesh or move the text");
      if (mesh.is_boundary(v)) {
        if (dropped)
          throw TopologyError(item_name(index) + ": the mesh is not manifold under the text: " +
                              "there is a hole at " + at() + why_dropped +
                              "; repair the mesh or move the text");
        throw InputError(item_name(index) + ": the text runs onto the mesh boundary at " + at() +
                         "; move the curve away from the edge or make the text smaller");
      }
    }
  }
}

// Contours whose winding numbers contradict each other (BuildReport::winding_consistent
// false): a mapped outline that bounds no region of the surface (it runs around a handle
// or a thin part of the mesh), or one whose outside is two large regions of different
// winding. Which side is text is then undefined and core/patch's labelling is a guess, an
// arbitrary solid: refused. Overlapping contours (a glyph's own, or parts folded over by
// the mapping) still give every face one winding number and a closed solid under the
// nonzero rule, so they stay warnings (layout names folded glyphs).
void check_winding(const BuildReport& b, const MappedText& text, const ProjectItem& item,
                   size_t index) {
  if (b.winding_consistent) return;
  std::string glyphs;
  for (int g : b.inconsistent_glyphs) {
    if (g < 0 || g >= static_cast<int>(text.glyphs.size())) continue;
    glyphs += (glyphs.empty() ? "'" : ", '") + text.glyphs[g].text + "'";
  }
  const bool one = b.inconsistent_glyphs.size() == 1;
  throw InputError(item_name(index) + " (" + item_title(item.text, item.svg.string()) + "): the " +
                   (glyphs.empty() ? std::string("outlines of the text do")
                                   : (one ? "outline of glyph " : "outlines of glyphs ") +
                                         glyphs + (one ? " does" : " do")) +
                   " not bound a region of the surface after mapping (it runs around a "
                   "handle or a thin part of the mesh), so which side is text is undefined; "
                   "make the text smaller or move the curve to a wider part of the mesh");
}

ItemReport make_item_report(const ProjectItem& item, const GlyphRun& run,
                            const MappedText& text, const ItemCurve& curve) {
  ItemReport r;
  r.text = item.text;
  r.svg = item.svg.string();
  r.font_family = run.font_family;
  r.font_file = run.font_file;
  r.size = text.scale;
  r.mapping = to_string(item.mapping);
  r.offset = item.offset;
  r.text_only = item.text_only;
  r.curve_length = curve.curve.length;
  r.glyphs = glyph_reports(text);
  r.curve_points = curve_point_reports(curve.snapped, item.curve);
  r.warnings = curve.warnings();
  r.warnings.insert(r.warnings.end(), text.warnings.begin(), text.warnings.end());
  return r;
}

// Every item valid on its own, and no two items' solids meet: the merged patch checked
// exactly when there are several (report.valid_solid, report.invalid_reason).
void check_items_apart(const PipelineMesh& pm, PipelineResult& result, const PipelineOptions& options) {
  Report& report = result.report;
  report.valid_solid = true;
  for (size_t i = 0; i < report.items.size(); ++i)
    if (!report.items[i].valid_solid) {
      report.valid_solid = false;
      if (report.invalid_reason.empty())
        report.invalid_reason = item_name(i) + " (" + item_title(report.items[i].text, report.items[i].svg) +
                                "): " +
                                (report.items[i].invalid_reason.empty()
                                     ? std::string("the solid was not checked")
                                     : report.items[i].invalid_reason);
    }
  if (!report.valid_solid || result.items.size() < 2) return;
  throw_if_cancelled(options.cancel);
  const auto t0 = Clock::now();
  std::vector<int> item_of_face;  // merged patch face -> item (merge_patches keeps the order)
  for (size_t i = 0; i < result.items.size(); ++i)
    item_of_face.insert(item_of_face.end(), result.items[i].patch.faces.size(), static_cast<int>(i));
  std::set<std::pair<size_t, size_t>> meeting;
  // Each item's own check saw its faces against each other and the base: only pairs across
  // items are new.
  for (const PatchIntersection& x :
       find_patch_parts_meeting(pm.mesh, result.patch, item_of_face, options.cancel)) {
    const size_t a = item_of_face[x.patch_face], b = item_of_face[x.other];
    meeting.insert({std::min(a, b), std::max(a, b)});
    result.patch.face_intersects.resize(result.patch.faces.size(), 0);
    result.patch.face_intersects[x.patch_face] = result.patch.face_intersects[x.other] = 1;
  }
  report.times.text_generation_ms += ms_since(t0);
  if (meeting.empty()) return;
  report.valid_solid = false;
  const auto [a, b] = *meeting.begin();
  report.invalid_reason = item_name(a) + " and " + item_name(b) +
                          " intersect each other (exact check): move one item or lower its offset";
  report.warnings.push_back(report.invalid_reason);
}

// The base's own intersecting pairs that the output keeps (core/project/base_check.h): with
// any, the output is not a valid solid however valid the text.
void check_base_kept(const PipelineMesh& pm, PipelineResult& result) {
  const BaseCheck& base = pm.base_check->result();
  Report& report = result.report;
  report.mesh_self_intersection_pairs = static_cast<int>(base.intersecting.size());
  report.times.base_check_ms = base.ms;
  const auto kept = kept_base_intersections(base, result.patch.replaced_faces);
  if (kept.empty()) return;
  const std::string why = describe_base_intersections(pm.mesh, pm.file, kept) +
                          ", and the output keeps them: repair the mesh first";
  report.valid_solid = false;
  report.invalid_reason = report.invalid_reason.empty() ? why : report.invalid_reason + "; " + why;
  report.warnings.push_back(why);
}

PipelineItemResult run_item(const PipelineMesh& pm, const ProjectItem& item, size_t index,
                            FontCache& fonts, const PipelineOptions& options,
                            std::shared_ptr<const ItemFront> front, ItemReport& report,
                            BuildOptions::AroundGroupChecks around_group_checks) {
  const auto t_item = Clock::now();
  check_item(item, index, pm.geometry.bbox.diagonal());
  PipelineItemResult out;
  StageTimes times;
  BuildOptions build_opt;
  build_opt.offset = item.offset;
  build_opt.text_only = item.text_only;
  build_opt.normals = item.normal_mode;
  build_opt.find_max_valid_offset = options.find_max_valid_offset;
  build_opt.query = &pm.query;
  build_opt.cancel = options.cancel;
  build_opt.around_group_checks = std::move(around_group_checks);
  // Glyph groups the layout has moved past are built while it places the rest
  // (docs/ARCHITECTURE.md, "Glyphs on both cores").
  std::optional<GroupsAhead> ahead;

  if (!front || !front->complete()) {
    FrontOptions fo;
    ahead.emplace(pm.mesh, pm.geometry, build_opt, options.text_parts);
    fo.on_glyph_placed = [&ahead](const MappedText& text, int glyph) { ahead->placed(text, glyph); };
    fo.snap.max_distance_fraction = options.max_snap_fraction;
    fo.snap.point_name = [&](size_t p) {
      return options.point_name ? options.point_name(index, p)
                                : item_name(index) + ".curve[" + std::to_string(p) + "]";
    };
    fo.before_stage = [&](PipelineStage s) { checkpoint(options, s, index); };
    // Isolated, so that the layout's parallel loops never take a group's build (it is spawned
    // in a region of its own) while they wait for their own tasks.
    tbb::this_task_arena::isolate([&] { front = update_item_front(pm, item, fonts, fo); });
    if (front->failure) std::rethrow_exception(front->failure);
    GEOTEXT_ASSERT(front->complete(), "an item's front half without an error ran every stage");
  } else if (!front->text->missing.empty()) {
    shape_item(fonts, item);  // a preview's run may lack glyphs; the build refuses them
  }
  const ItemCurve& ic = *front->curve;
  times.snap_ms = ic.snap_ms;
  times.placement_curve_ms = ic.curve_ms;
  out.curve_points = ic.points;
  out.curve = ic.curve;
  times.shaping_ms = front->shape_ms;
  const LayoutTimings& lt = front->layout_timings;
  out.text = *front->text;
  times.outline_mapping_ms = lt.mapping_ms;
  times.curve_generation_ms = lt.curves_ms;
  times.self_intersection_ms = lt.self_intersection_ms;
  times.collision_ms = lt.collision_ms;
  check_mapped(out.text, index);
  std::vector<PrintFinding> printability;
  if (options.min_feature > 0 || options.min_height > 0) {
    PrintabilityOptions po;
    po.min_feature = options.min_feature;
    po.min_height = item.text_only ? 0.0 : options.min_height;
    po.offset = item.offset;
    po.unit = options.unit_suffix;
    printability = check_printability(pm.geometry, out.text, po);
  }

  checkpoint(options, PipelineStage::Build, index);
  auto t0 = Clock::now();
  out.patch = build_text(pm.mesh, pm.geometry, out.text, build_opt, &out.build,
                         options.text_parts ? &out.text_part : nullptr, ahead ? &*ahead : nullptr);
  times.text_generation_ms = ms_since(t0);
  check_region(pm, out.patch, index);
  check_winding(out.build, out.text, item, index);

  report = make_item_report(item, *front->run, out.text, ic);
  for (const PrintFinding& f : printability) report.warnings.push_back("printability: " + f.message);
  report.printability = std::move(printability);
  const BuildReport& b = out.build;
  report.warnings.insert(report.warnings.end(), b.warnings.begin(), b.warnings.end());
  report.volume_change = b.volume_change;
  report.text_area = b.text_area;
  report.self_intersections = b.self_intersections;
  report.valid_solid = b.valid_solid;
  report.max_valid_offset = b.max_valid_offset;
  report.offset_field = b.offset_field;
  report.collisions = b.collisions;
  report.invalid_reason = b.invalid_reason;
  if (b.text_part_intersections > 0) {
    // The 3MF's text part is built along the patch's own directions, so this is rare: a
    // bottom and a wall that meet where the patch itself is clear.
    report.valid_solid = false;
    const std::string why = "the text part (the text's own solid) intersects itself (" +
                            std::to_string(b.text_part_intersections) +
                            " intersecting triangle pairs, exact check)";
    report.invalid_reason = report.invalid_reason.empty() ? why : report.invalid_reason + "; " + why;
    report.warnings.push_back(why);
  }
  report.patch_seamless = b.seamless;
  report.patch_manifold = b.manifold;
  ReportCounts& c = report.counts;
  c.glyphs = lt.glyphs;
  c.contours = lt.contours;
  c.control_points = lt.control_points;
  c.outline_points = lt.outline_points;
  c.faces_cut = b.faces_cut;
  c.text_faces = b.text_faces;
  c.boundary_vertices = b.v_pair;
  c.replaced_faces = static_cast<int>(out.patch.replaced_faces.size());
  c.patch_faces = static_cast<int>(out.patch.faces.size());
  c.glyph_groups = b.glyph_groups;
  times.total_ms = ms_since(t_item);
  report.times = times;
  return out;
}

// The output's copy of the base, made on a oneTBB task while the items are laid out and
// built: it needs no patch, and it is the one O(mesh) step of a run (docs/ARCHITECTURE.md,
// "Glyphs on both cores"). Whatever ends the run, the copy is waited for before `out` goes.
class BaseCopyBeside {
 public:
  BaseCopyBeside(const Mesh& base, Mesh& out) {
    // Room for a patch of this many vertices and faces; a larger one grows the arrays once.
    constexpr size_t kPatchRoom = 1 << 16;
    tasks_.run([this, &base, &out] {
      copy_base(base, out, kPatchRoom, 2 * kPatchRoom);
      done_.store(true, std::memory_order_release);
    });
  }
  ~BaseCopyBeside() {
    try {
      tasks_.wait();
    } catch (...) {  // the run is ending on another exception already; the copy goes with it
    }
  }
  void wait() { tasks_.wait(); }
  // True once the copy is made (on any thread; wait() belongs to the thread that made this).
  bool done() const { return done_.load(std::memory_order_acquire); }

 private:
  tbb::task_group tasks_;
  std::atomic<bool> done_{false};
};

// The output applied to the copy of the base beside the checks between an item's glyph groups
// (BuildOptions::around_group_checks), on the patch those checks judge. It stands when the
// pipeline's merged patch turns out to be that one; otherwise the output is made again.
struct OutputBeside {
  bool made = false;
  TextPatch patch;  // what it was made from: the parts apply_patch_to_copy reads
  std::exception_ptr error;
  double ms = 0.0;

  bool made_from(const TextPatch& p) const {
    return made && p.text_only == patch.text_only && p.base_vertex_count == patch.base_vertex_count &&
           same_bytes(p.replaced_faces, patch.replaced_faces) && same_bytes(p.vertices, patch.vertices) &&
           same_bytes(p.faces, patch.faces) && same_bytes(p.face_is_text, patch.face_is_text);
  }
  // Bit for bit: the output made from one is then byte for byte the other's.
  template <class T>
  static bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
    static_assert(std::is_trivially_copyable_v<T>);
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
  }
};

// The picking BVH, with the geometry cache built into `geometry` on a oneTBB task beside it:
// the two only read the mesh, and the BVH's own parallel build takes whatever core the
// geometry leaves.
SurfaceQuery query_beside_geometry(const Mesh& mesh, MeshGeometry& geometry) {
  tbb::task_group beside;
  beside.run([&] { geometry = make_mesh_geometry(mesh); });
  std::optional<SurfaceQuery> query;
  try {
    query.emplace(mesh);
  } catch (...) {
    beside.wait();
    throw;
  }
  beside.wait();
  return std::move(*query);
}

// build_output, onto the copy of the base made beside the run when there is one (the time
// spent waiting for it counts as the output's).
void make_output(const PipelineMesh& pm, PipelineResult& result, BaseCopyBeside* base_copy,
                 const OutputBeside* beside = nullptr) {
  auto t0 = Clock::now();
  if (base_copy) base_copy->wait();
  const bool made_beside = beside && beside->made_from(result.patch);
  if (made_beside && beside->error) std::rethrow_exception(beside->error);
  // A copy the output was made on beside the checks, from a patch that did not stand, is
  // made again.
  const bool copy_ready = base_copy && !(beside && beside->made);
  std::vector<const TextPatch*> parts;
  for (const PipelineItemResult& it : result.items)
    if (!it.text_part.faces.empty()) parts.push_back(&it.text_part);
  if (!parts.empty()) patch_to_mesh(merge_patches(parts), result.text_part);
  if (result.patch.text_only) {
    patch_to_mesh(result.patch, result.output);
    result.output_text_faces.assign(result.output.n_faces(), true);
  } else if (!made_beside) {
    if (!copy_ready)
      copy_base(pm.mesh, result.output, result.patch.vertices.size(), result.patch.faces.size());
    apply_patch_to_copy(pm.mesh, result.patch, result.output, pm.unused_vertices,
                        &result.output_text_faces);
  }
  Report& report = result.report;
  report.times.apply_ms = ms_since(t0) + (made_beside ? beside->ms : 0.0);
  report.counts.output_vertices = static_cast<int>(result.output.n_vertices());
  report.counts.output_faces = static_cast<int>(result.output.n_faces());
}

}  // namespace

// Members are initialised in their order: the mesh first (read in place), the check that
// reads it once started, then the caches. The check starts when the caches are built, so
// that the load has both cores (docs/ARCHITECTURE.md, "Loading").
PipelineMesh::PipelineMesh(const std::filesystem::path& path, bool start_base_check)
    : load(load_mesh(path, mesh)),
      file(path.string()),
      base_check(std::make_unique<BaseCheckTask>(mesh, BaseCheckTask::ReadWhenStarted{})),
      query(query_beside_geometry(mesh, geometry)),
      unused_vertices(geotext::unused_vertices(mesh)) {
  if (start_base_check) base_check->start();
}

PipelineMesh::PipelineMesh(const Mesh& m, std::string f, LoadReport l)
    : mesh(m),  // the one copy: OpenMesh meshes have no move constructor
      load(std::move(l)),
      file(std::move(f)),
      base_check(std::make_unique<BaseCheckTask>(mesh, BaseCheckTask::ReadWhenStarted{})),
      query(query_beside_geometry(mesh, geometry)),
      unused_vertices(geotext::unused_vertices(mesh)) {}

std::shared_ptr<const PipelineMesh> make_pipeline_mesh(Mesh mesh, std::string file,
                                                       LoadReport load) {
  return std::make_shared<PipelineMesh>(mesh, std::move(file), std::move(load));
}

std::shared_ptr<const PipelineMesh> load_pipeline_mesh(const std::filesystem::path& path,
                                                       bool start_base_check) {
  const auto t0 = Clock::now();
  auto pm = std::make_shared<PipelineMesh>(path, start_base_check);
  pm->load_ms = ms_since(t0);
  return pm;
}

Font FontCache::get(const std::string& spec, const std::vector<FontVariation>& variations) {
  const std::string key = spec + "\n" + format_font_variations(variations);
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = fonts_.find(key);
  if (it != fonts_.end()) return it->second;
  Font font = load_font(spec, variations);
  fonts_.emplace(key, font);
  return font;
}

void build_output(const PipelineMesh& pm, PipelineResult& result) { make_output(pm, result, nullptr); }

PipelineResult run_pipeline(const PipelineMesh& pm, const std::vector<ProjectItem>& items,
                            FontCache& fonts, const PipelineOptions& options,
                            const std::vector<std::shared_ptr<const ItemFront>>& fronts) {
  GEOTEXT_ASSERT(fronts.empty() || fronts.size() == items.size(), "one front per item");
  const auto t_start = Clock::now();
  if (items.empty()) throw InputError("there is no text item to build");
  for (size_t i = 1; i < items.size(); ++i)
    if (items[i].text_only != items[0].text_only)
      throw InputError(item_name(0) + " and " + item_name(i) +
                       " differ in text_only: a project builds either text on the mesh or "
                       "text solids alone, not both");
  PipelineResult result;
  Report& report = result.report;
  report.mesh = pm.file;
  report.mesh_vertices = static_cast<int>(pm.mesh.n_vertices());
  report.mesh_faces = static_cast<int>(pm.mesh.n_faces());
  report.mesh_bbox_diagonal = pm.geometry.bbox.diagonal();
  const bool check_base = options.check_base && pm.base_check && !items[0].text_only;
  if (check_base) pm.base_check->start();
  // The output's copy of the base starts once the first item's placement curve is done (its
  // spans take both cores; a copy beside them slows them more than it gains), or at the first
  // build when the fronts came ready-made.
  std::optional<BaseCopyBeside> base_copy;
  const bool copy_beside = options.build_output && !items[0].text_only;
  PipelineOptions item_options = options;
  item_options.on_stage = [&](PipelineStage stage, size_t item) {
    if (copy_beside && !base_copy && stage >= PipelineStage::Layout)
      base_copy.emplace(pm.mesh, result.output);
    if (options.on_stage) options.on_stage(stage, item);
  };

  // One item: its patch is the output's, so the output is applied beside the checks between
  // its glyph groups, once the copy of the base is ready (docs/ARCHITECTURE.md, "Glyphs on
  // both cores").
  OutputBeside beside;
  BuildOptions::AroundGroupChecks output_beside;
  if (copy_beside && items.size() == 1)
    output_beside = [&](const TextPatch& patch, const std::function<void()>& checks) {
      if (beside.made || !base_copy || !base_copy->done()) return checks();
      const auto t0 = Clock::now();
      beside.made = true;
      beside.patch = patch;
      // The checks' own errors (Cancelled) go on to build_text; the output's are kept for
      // make_output, which raises them only if this patch stands.
      bool checked = false;
      std::exception_ptr checks_error;
      auto run_checks = [&] {
        checked = true;
        try {
          checks();
        } catch (...) {
          checks_error = std::current_exception();
        }
      };
      try {
        apply_patch_to_copy(pm.mesh, patch, result.output, pm.unused_vertices,
                            &result.output_text_faces, run_checks);
      } catch (...) {
        beside.error = std::current_exception();
      }
      beside.ms = ms_since(t0);
      if (!checked) checks();  // the output failed before it could start them
      if (checks_error) std::rethrow_exception(checks_error);
    };

  for (size_t i = 0; i < items.size(); ++i) {
    ItemReport ir;
    result.items.push_back(run_item(pm, items[i], i, fonts, item_options,
                                    fronts.empty() ? nullptr : fronts[i], ir, output_beside));
    // The output's time inside the build is its own (`apply`), not text generation.
    if (beside.made) ir.times.text_generation_ms = std::max(0.0, ir.times.text_generation_ms - beside.ms);
    report.times += ir.times;
    report.counts += ir.counts;
    for (const std::string& w : ir.warnings) report.warnings.push_back(item_name(i) + ": " + w);
    report.items.push_back(std::move(ir));
  }

  checkpoint(options, PipelineStage::Merge);
  std::vector<const TextPatch*> patches;
  for (const PipelineItemResult& it : result.items) patches.push_back(&it.patch);
  result.patch = merge_patches(patches);  // throws InputError naming overlapping items
  check_items_apart(pm, result, options);
  if (check_base) check_base_kept(pm, result);

  if (options.build_output) {
    checkpoint(options, PipelineStage::Output);
    make_output(pm, result, base_copy ? &*base_copy : nullptr, &beside);
  }
  report.times.total_ms = ms_since(t_start);
  if (options.build_output && options.check_output) {
    checkpoint(options, PipelineStage::Check);
    auto t0 = Clock::now();
    // With the base's figures known, only what the patch changed is looked at.
    std::optional<OutputCheck> local;
    if (check_base)
      local = check_output_local(pm.mesh, pm.base_check->result().topology, result.patch);
    const bool base_known = check_base || (pm.base_check && pm.base_check->ready());
    report.output = local        ? *local
                    : base_known ? check_output(pm.base_check->result().topology, result.output)
                                 : check_output(pm.mesh, result.output);
    report.times.check_ms = ms_since(t0);
    if (report.output.input_closed && report.output.input_manifold &&
        !(report.output.closed && report.output.manifold && report.output.oriented))
      report.warnings.push_back("the input is closed and manifold but the output is not (" +
                                std::to_string(report.output.boundary_edges) +
                                " boundary edges, " +
                                std::to_string(report.output.non_manifold_vertices) +
                                " non-manifold vertices)");
    if (!result.patch.text_only && !report.output.input_closed)
      report.warnings.push_back(
          "the input mesh is open, so the output is open too: it is not a closed solid (a 3D "
          "printer needs one; close the mesh's holes first, or build the text as a solid of its "
          "own, text only)");
  }
  return result;
}

ProjectItem with_snapped_curve(const MeshGeometry& geom, const ProjectItem& item,
                               const PipelineItemResult& result) {
  ProjectItem out = item;
  GEOTEXT_ASSERT(result.curve_points.size() == item.curve.size(), "curve point count");
  for (size_t i = 0; i < out.curve.size(); ++i) {
    const SurfacePoint& p = result.curve_points[i];
    out.curve[i].face = p.face;
    out.curve[i].bary = p.bary;
    out.curve[i].position = position(geom, p);
  }
  return out;
}


}  // namespace geotext
