// Emboss / engrave / imprint / text-only patches (see the header).
#include "core/patch/build_text.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "core/base/errors.h"
#include "core/base/format_number.h"
#include "core/base/timing.h"
#include "core/geodesic/surface_query.h"
#include "core/patch/check_patch.h"
#include "core/patch/describe_intersections.h"
#include "core/patch/offset_patch.h"

namespace geotext {
namespace {

using namespace offset_patch;  // the offset and its patch, along a field (offset_patch.h)

// A built candidate and its exact check.
struct Tried {
  Built built;
  std::vector<PatchIntersection> pairs;
  std::optional<PatchTopology> topology;  // of built.patch, when found beside the check
  std::string field;  // the field's name, or "per piece (...)" for a composition
  PieceDirections dirs;  // what it was built along (pointers into build_best's `store`)
};

// The exact check of a candidate and, beside it, the topology check the kept candidate needs
// (mostly the first one tried): a core that runs out of glyph groups takes the topology
// while the check goes on, instead of after it.
void check_candidate(const Mesh& mesh, Tried& t, const BuildOptions& opt, bool with_topology) {
  if (!with_topology) {
    t.pairs = find_patch_intersections(mesh, t.built.patch, opt.query, opt.cut_checks);
    return;
  }
  // oneTBB runs the last function on the calling thread and leaves the others to be taken.
  tbb::parallel_invoke([&] { t.topology = check_patch_topology(mesh, t.built.patch); },
                       [&] {
                         t.pairs = find_patch_intersections(mesh, t.built.patch, opt.query, opt.cut_checks);
                       });
}

// Intersecting pairs touching each piece of T_F (a pair between two pieces counts for both).
std::map<int, int> pairs_by_piece(const Tried& t) {
  std::map<int, int> out;
  for (const PatchIntersection& x : t.pairs) {
    const int a = t.built.face_piece[x.patch_face];
    const int b = x.other_is_base ? -1 : t.built.face_piece[x.other];
    if (a >= 0) ++out[a];
    if (b >= 0 && b != a) ++out[b];
  }
  return out;
}

// Per region vertex, the direction a composition offsets it along (the first piece's at a
// pinch; vertices outside T_F keep the surface normal).
std::vector<Vec3> vertex_directions(const Prepared& p, const PieceDirections& dirs) {
  const TextRegion& region = *p.region;
  std::vector<Vec3> out = p.surface;
  std::vector<uint8_t> done(out.size(), 0);
  for (size_t i = 0; i < region.triangles.size(); ++i) {
    if (!region.inside[i]) continue;
    const Directions& dir = *dirs[p.piece[i]];
    for (int v : region.triangles[i]) {
      if (done[v]) continue;
      done[v] = 1;
      out[v] = dir.per_piece ? dir.at_piece.at(p.piece[i]) : dir.at_vertex[v];
    }
  }
  return out;
}

// Region vertices of the faces in `t`'s intersecting pairs, added to `hot`.
void mark_intersecting(const Tried& t, int nb, std::vector<uint8_t>& hot) {
  auto mark = [&](int face) {
    for (int pv : t.built.patch.faces[face]) {
      if (pv < nb) continue;
      const int v = t.built.source[pv - nb];
      if (v >= 0) hot[v] = 1;
    }
  };
  for (const PatchIntersection& x : t.pairs) {
    mark(x.patch_face);
    if (!x.other_is_base) mark(x.other);
  }
}

// Per region vertex, its neighbours along the edges of T_F triangles.
std::vector<std::vector<int>> text_rings(const TextRegion& region) {
  std::vector<std::vector<int>> ring(region.vertices.size());
  for (size_t i = 0; i < region.triangles.size(); ++i) {
    if (!region.inside[i]) continue;
    for (int k = 0; k < 3; ++k) {
      const int u = region.triangles[i][k], v = region.triangles[i][(k + 1) % 3];
      if (std::find(ring[u].begin(), ring[u].end(), v) == ring[u].end()) ring[u].push_back(v);
      if (std::find(ring[v].begin(), ring[v].end(), u) == ring[v].end()) ring[v].push_back(u);
    }
  }
  return ring;
}

// `base` with every connected cluster of `hot` vertices (along `ring`) offset along the
// cluster's mean direction: there the text is translated, which keeps its shape.
Directions translate_clusters(const Prepared& p, const std::vector<std::vector<int>>& ring,
                              const std::vector<Vec3>& base, const std::vector<uint8_t>& hot,
                              double d) {
  Directions out;
  out.at_vertex = base;
  std::vector<uint8_t> seen(base.size(), 0);
  std::vector<int> cluster;
  for (size_t s = 0; s < base.size(); ++s) {
    if (!hot[s] || seen[s]) continue;
    cluster.assign(1, static_cast<int>(s));
    seen[s] = 1;
    Vec3 sum(0.0);
    for (size_t i = 0; i < cluster.size(); ++i) {
      const int v = cluster[i];
      sum += base[v];
      for (int w : ring[v])
        if (hot[w] && !seen[w]) seen[w] = 1, cluster.push_back(w);
    }
    if (!(glm::length(sum) > 0)) continue;
    const Vec3 mean = glm::normalize(sum);
    for (int v : cluster) out.at_vertex[v] = mean;
  }
  relax_folds(p, out, d);
  return out;
}

// True when candidate a is better than b: valid before invalid, unfolded before folded,
// fewer intersecting pairs before more.
bool better(const Tried& a, const Tried& b) {
  if (a.pairs.empty() != b.pairs.empty()) return a.pairs.empty();
  if (a.pairs.empty()) return a.built.folded_faces == 0 && b.built.folded_faces > 0;
  return a.pairs.size() < b.pairs.size();
}

// Where `best` still intersects, the text is translated: each connected cluster of region
// vertices of intersecting faces moves along the cluster's mean direction (a narrow wedge of
// an outline, whose two walls stand closer than the field's variation over its depth, keeps
// its shape), the rest as before. Rounds add the vertices of what still intersects, so a
// cluster grows until its translation holds; the best candidate is returned.
Tried translate_in_places(const Mesh& mesh, const Prepared& p, Tried best, double d,
                          const BuildOptions& opt, std::deque<Directions>& store) {
  constexpr int kRounds = 4;
  const int nb = static_cast<int>(mesh.n_vertices());
  if (best.pairs.empty()) return best;
  const std::vector<std::vector<int>> ring = text_rings(*p.region);
  const std::vector<Vec3> base = vertex_directions(p, best.dirs);
  std::vector<uint8_t> hot(base.size(), 0);
  mark_intersecting(best, nb, hot);
  const std::string name = best.field + ", translated in places";
  for (int round = 0; round < kRounds && !best.pairs.empty(); ++round) {
    throw_if_cancelled(opt.cancel);
    store.push_back(translate_clusters(p, ring, base, hot, d));
    Tried t;
    t.field = name;
    t.dirs = every_piece(p, store.back());
    t.built = make_patch(mesh, p, t.dirs, d, opt.text_only);
    check_candidate(mesh, t, opt, true);
    mark_intersecting(t, nb, hot);  // the next round's clusters grow by what still intersects
    if (better(t, best)) best = std::move(t);
  }
  return best;
}

// Builds the fields in order and keeps the first whose patch is free of intersections and
// folds. Failing that, each piece of the text takes the first field under which no
// intersection touches it (the pieces' offset copies and walls are separate, so fields can
// be mixed), and the composition is checked like the others; the best of these is then
// translated where it still intersects (with `translate`). Of everything built, the first
// free of intersections wins, failing that the one with the fewest intersecting pairs.
// Without the check, the first field. The directions built are kept in `store` (a deque:
// its elements stay put), which the result's `dirs` point into.
// The unchecked candidate of one field; its directions are kept in `store`.
Tried make_candidate(const Mesh& mesh, const MeshGeometry& geom, const Prepared& p, const Field& f,
                     double d, const BuildOptions& opt, std::deque<Directions>& store) {
  Tried t;
  t.field = f.name;
  store.push_back(make_directions(mesh, geom, p, f, d));
  t.dirs = every_piece(p, store.back());
  t.built = make_patch(mesh, p, t.dirs, d, opt.text_only);
  return t;
}

// `made`: the first field's candidate, made beforehand (make_candidate), its directions the
// last in `store`.
Tried build_best(const Mesh& mesh, const MeshGeometry& geom, const Prepared& p,
                 const std::vector<Field>& fields, double d, const BuildOptions& opt,
                 std::deque<Directions>& store, bool translate = true, bool with_topology = true,
                 std::optional<Tried> made = std::nullopt) {
  auto finish = [&](Tried t) {
    return translate ? translate_in_places(mesh, p, std::move(t), d, opt, store) : t;
  };
  std::optional<Tried> best;
  const size_t first = store.size() - (made ? 1 : 0);  // fields.front()'s directions
  std::vector<std::map<int, int>> dirty;  // per field: pairs per piece
  for (const Field& f : fields) {
    throw_if_cancelled(opt.cancel);
    Tried t;
    if (made) {
      t = std::move(*made);
      made.reset();
    } else {
      t = make_candidate(mesh, geom, p, f, d, opt, store);
    }
    if (!opt.check_self_intersections) return t;
    check_candidate(mesh, t, opt, with_topology);
    if (t.pairs.empty() && t.built.folded_faces == 0) return t;
    dirty.push_back(pairs_by_piece(t));
    if (!best || better(t, *best)) best = std::move(t);
  }
  if (fields.size() < 2 || best->pairs.empty()) return std::move(*best);
  // Per piece, the first field that leaves it clean; failing that, the one with the fewest
  // pairs touching it.
  throw_if_cancelled(opt.cancel);
  PieceDirections mixed(p.piece.size(), nullptr);
  std::set<int> used;
  for (size_t i = 0; i < p.piece.size(); ++i) {
    const int piece = p.piece[i];
    if (p.region->inside[i] == 0 || mixed[piece]) continue;
    size_t pick = 0;
    int fewest = std::numeric_limits<int>::max();
    for (size_t f = 0; f < fields.size(); ++f) {
      auto it = dirty[f].find(piece);
      const int n = it == dirty[f].end() ? 0 : it->second;
      if (n < fewest) fewest = n, pick = f;
      if (n == 0) break;
    }
    mixed[piece] = &store[first + pick];
    used.insert(static_cast<int>(pick));
  }
  if (used.size() < 2) return finish(std::move(*best));  // the same as one of the fields
  Tried t;
  t.field = "per piece (";
  for (int f : used) t.field += std::string(f == *used.begin() ? "" : ", ") + fields[f].name;
  t.field += ")";
  t.built = make_patch(mesh, p, mixed, d, opt.text_only);
  t.dirs = std::move(mixed);
  check_candidate(mesh, t, opt, with_topology);
  if (better(t, *best)) best = std::move(t);
  return finish(std::move(*best));
}

}  // namespace

// build_text_together's state between its halves. `prepared` and the candidates point into
// it (at `region`, into `directions`): a draft stays where draft_text made it.
struct TextDraft {
  const Mesh* mesh = nullptr;
  const MeshGeometry* geom = nullptr;
  std::vector<const MappedContour*> contours;
  BuildOptions opt;
  const MappedText* text = nullptr;
  BuildReport rep;
  TextRegion region;
  Prepared prepared;
  std::vector<Field> fields;
  std::deque<Directions> directions;
  std::optional<Tried> first;  // the first field's candidate, unchecked
  double ms_first = 0;         // making it: part of the choice, so of ms_self_intersection
};

void TextDraftDeleter::operator()(TextDraft* draft) const { delete draft; }

TextDraftPtr draft_text(const Mesh& mesh, const MeshGeometry& geom,
                        const std::vector<const MappedContour*>& contours, const BuildOptions& opt,
                        const MappedText* text) {
  TextDraftPtr draft(new TextDraft);
  draft->mesh = &mesh;
  draft->geom = &geom;
  draft->contours = contours;
  draft->opt = opt;
  draft->text = text;
  BuildReport& rep = draft->rep;
  const double d = opt.offset;
  if (!std::isfinite(d)) throw InputError("offset must be a finite number (got " + std::to_string(d) + ")");
  double diag = geom.bbox.diagonal();
  if (std::abs(d) > diag)
    throw InputError("offset " + std::to_string(d) + " is larger than the whole mesh (bounding box diagonal " +
                     std::to_string(diag) + "); use a smaller --offset");
  if (opt.text_only && d == 0)
    throw InputError("a text-only solid needs a nonzero offset (its thickness)");
  GEOTEXT_ASSERT(geom.num_faces == static_cast<int>(mesh.n_faces()),
                 "build_text: the MeshGeometry was made from another mesh");

  // 1. Cut.
  throw_if_cancelled(opt.cancel);
  auto t0 = Clock::now();
  CutOverlay overlay = embed_contours(mesh, contours, opt.cut);
  rep.ms_cut = ms_since(t0);
  rep.contours = static_cast<int>(contours.size());
  rep.contour_points = overlay.stats.contour_points;
  rep.faces_cut = overlay.stats.faces_cut;
  rep.fast_path_faces = overlay.stats.fast_path_faces;
  rep.cdt_faces = overlay.stats.cdt_faces;
  rep.crossing_points = overlay.stats.crossing_points;

  // 2. Label.
  throw_if_cancelled(opt.cancel);
  t0 = Clock::now();
  LabelOptions label = opt.label;
  if (text) label.min_piece_width = std::max(label.min_piece_width, opt.min_piece_width_em * text->scale);
  draft->region = label_winding(mesh, geom, overlay, contours, label);
  const TextRegion& region = draft->region;
  rep.ms_label = ms_since(t0);
  rep.winding_consistent = region.winding_consistent;
  rep.text_faces = region.text_triangle_count;
  rep.enclosed_base_faces = region.enclosed_base_faces;
  rep.v_pair = static_cast<int>(region.boundary_vertices.size());
  for (const auto& w : region.warnings)
    if (w.rfind("cutting: the outlines do not bound", 0) != 0) rep.warnings.push_back(w);
  if (!region.winding_consistent) {
    std::set<int> glyphs;
    for (int c : region.inconsistent_contours) glyphs.insert(contours[c]->glyph);
    rep.inconsistent_glyphs.assign(glyphs.begin(), glyphs.end());
    std::string names;
    for (int g : glyphs) names += (names.empty() ? "" : ", ") + glyph_label(text, g);
    rep.warnings.push_back("the outlines of " + (names.empty() ? std::string("the text") : names) +
                           " do not bound a consistent region (open, or around a handle of the "
                           "mesh); which side is text was not guessed");
  }

  // 3. Offset and stitch, along the first direction field whose solid is valid. The
  //    exact intersection check is part of choosing, so its time counts as the check's.
  throw_if_cancelled(opt.cancel);
  t0 = Clock::now();
  draft->prepared = prepare(mesh, geom, region, contours);
  draft->fields = fields_for(opt.normals, opt.smooth_radius, d);
  rep.ms_offset = ms_since(t0);
  throw_if_cancelled(opt.cancel);
  t0 = Clock::now();
  draft->first = make_candidate(mesh, geom, draft->prepared, draft->fields.front(), d, opt, draft->directions);
  draft->ms_first = ms_since(t0);
  return draft;
}

TextPatch finish_text(TextDraftPtr draft, BuildReport* report, TextPatch* text_part) {
  GEOTEXT_ASSERT(draft && draft->first, "finish_text: a draft is finished once");
  const Mesh& mesh = *draft->mesh;
  const MeshGeometry& geom = *draft->geom;
  const BuildOptions& opt = draft->opt;
  const MappedText* text = draft->text;
  const TextRegion& region = draft->region;
  const Prepared& prepared = draft->prepared;
  BuildReport local_report;
  BuildReport& rep = report ? *report : local_report;
  rep = std::move(draft->rep);
  const double d = opt.offset;
  const double diag = geom.bbox.diagonal();
  auto t0 = Clock::now();
  Tried chosen = build_best(mesh, geom, prepared, draft->fields, d, opt, draft->directions, true, true,
                            std::move(draft->first));
  TextPatch patch = std::move(chosen.built.patch);
  rep.offset_field = chosen.field;
  rep.text_area = chosen.built.text_area;
  rep.wall_faces = chosen.built.wall_faces;
  rep.folded_faces = chosen.built.folded_faces;
  if (opt.check_self_intersections) rep.self_intersections = static_cast<int>(chosen.pairs.size());
  if (text_part && d != 0 && !opt.text_only) {
    // The text's own solid along the very directions of the chosen patch: its offset side
    // and walls are the patch's, so it fills the embossing (or the engraving) exactly.
    Built solid = make_patch(mesh, prepared, chosen.dirs, d, true);
    if (opt.check_self_intersections)
      rep.text_part_intersections =
          static_cast<int>(find_patch_intersections(mesh, solid.patch, opt.query, opt.cut_checks).size());
    *text_part = std::move(solid.patch);
  }
  rep.ms_self_intersection = draft->ms_first + ms_since(t0);

  // 4. Checks.
  throw_if_cancelled(opt.cancel);
  t0 = Clock::now();
  for (const auto& [g, count] : chosen.built.folded_by_glyph)
    rep.warnings.push_back("offset " + format_number(d) + " exceeds the " +
                           std::string(d > 0 ? "concave" : "convex") + " radius of the surface under " +
                           glyph_label(text, g) + ": " + std::to_string(count) + " text faces turn over");
  if (d < 0 && opt.query) {
    rep.thickness_checked = true;
    std::map<int, double> thinnest;
    for (size_t i = 0; i < region.triangles.size(); ++i) {
      if (!region.inside[i]) continue;
      for (int k = 0; k < 3; ++k) {
        int v = region.triangles[i][k];
        Vec3 n = prepared.surface[v];
        double eps = 1e-7 * diag;
        auto hit = opt.query->pick(region.vertices[v].position - eps * n, -n, std::abs(d));
        if (!hit) continue;
        int g = prepared.glyph[i];
        auto it = thinnest.find(g);
        if (it == thinnest.end() || hit->distance < it->second) thinnest[g] = hit->distance + eps;
      }
    }
    for (const auto& [g, thick] : thinnest)
      rep.warnings.push_back("engraving " + format_number(-d) + " deep under " + glyph_label(text, g) +
                             " goes through the part, which is only " + format_number(thick) +
                             " thick there");
  }
  const PatchTopology topo = chosen.topology ? *chosen.topology : check_patch_topology(mesh, patch);
  rep.seamless = topo.seamless;
  rep.manifold = topo.manifold;
  rep.volume_change = patch_volume_change(mesh, patch);
  rep.ms_checks = ms_since(t0);

  if (opt.check_self_intersections) {
    rep.valid_solid = chosen.pairs.empty() && topo.seamless && topo.manifold;
    if (!chosen.pairs.empty()) {
      patch.face_intersects.assign(patch.faces.size(), 0);
      for (const PatchIntersection& x : chosen.pairs) {
        patch.face_intersects[x.patch_face] = 1;
        if (!x.other_is_base) patch.face_intersects[x.other] = 1;
      }
      rep.collisions = describe_intersections(mesh, geom, patch, chosen.pairs, text);
      if (opt.find_max_valid_offset && d != 0) {
        // Bisection on |offset|: the cut and the labels stay, only the offset is rebuilt.
        t0 = Clock::now();
        double lo = 0, hi = std::abs(d);
        const double sign = d > 0 ? 1.0 : -1.0;
        for (int step = 0; step < 10; ++step) {
          const double mid = 0.5 * (lo + hi);
          std::deque<Directions> store;
          // Without the translations: an offset valid without them is valid with them,
          // and the bisection stays ten builds of each field.
          Tried t = build_best(mesh, geom, prepared, fields_for(opt.normals, opt.smooth_radius, sign * mid),
                               sign * mid, opt, store, false, false);
          (t.pairs.empty() ? lo : hi) = mid;
        }
        rep.max_valid_offset = sign * lo;
        rep.ms_self_intersection += ms_since(t0);
      }
      rep.invalid_reason = intersection_message(rep.collisions, text, d, rep.max_valid_offset);
      rep.warnings.push_back(rep.invalid_reason);
    }
  }
  count_patch(mesh, patch, opt.text_only, rep);
  return patch;
}

TextPatch build_text_together(const Mesh& mesh, const MeshGeometry& geom,
                              const std::vector<const MappedContour*>& contours,
                              const BuildOptions& opt, BuildReport* report, const MappedText* text,
                              TextPatch* text_part) {
  if (report) *report = BuildReport{};
  return finish_text(draft_text(mesh, geom, contours, opt, text), report, text_part);
}

void count_patch(const Mesh& mesh, const TextPatch& patch, bool text_only, BuildReport& report) {
  report.patch_vertices = static_cast<int>(patch.vertices.size());
  report.patch_faces = static_cast<int>(patch.faces.size());
  report.replaced_faces = static_cast<int>(patch.replaced_faces.size());
  report.output_faces = text_only ? report.patch_faces
                                  : static_cast<int>(mesh.n_faces()) - report.replaced_faces + report.patch_faces;
}

}  // namespace geotext
