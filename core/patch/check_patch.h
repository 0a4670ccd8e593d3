// Checks of a built patch, used by build_text's report and by the tests: local topology of the
// output around the patch, its volume change, and triangle-pair self-intersections.
#pragma once

#include <array>
#include <atomic>
#include <utility>
#include <vector>

#include "core/base/index_map.h"
#include "core/patch/text_patch.h"
#include "core/geodesic/surface_query.h"
#include "core/mesh/mesh.h"

namespace geotext {

struct PatchTopology {
  bool seamless = true;  // each patch edge has exactly one opposite edge (patch or kept base face)
  bool manifold = true;  // each patch vertex's faces form a single fan
  int open_edges = 0;    // patch edges with no opposite edge
  int duplicate_edges = 0;     // directed edges used twice (orientation flips or overlaps)
  int non_manifold_vertices = 0;
};

// Topology of base-minus-replaced-plus-patch around the patch, in O(patch). With a closed,
// manifold base, seamless && manifold means the output is closed, manifold and oriented.
PatchTopology check_patch_topology(const Mesh& base, const TextPatch& patch);
// The same, counting only the edges and vertex fans at the base vertices in `at` (and the
// replaced region's border edges at them). Patches merged from parts that were each checked
// whole need checking again only where two parts touch: elsewhere every edge and fan sees
// the same faces as in its own part (core/patch/build_text_groups.cpp).
PatchTopology check_patch_topology_at(const Mesh& base, const TextPatch& patch, const IndexMap& at);

// Signed volume of the output minus that of the base (divergence theorem over the patch and
// the replaced faces only); for a text-only patch, the solid's volume.
double patch_volume_change(const Mesh& base, const TextPatch& patch);

// Pairs (i, j), i <= j, of triangles that intersect beyond the vertices and edges they share,
// decided exactly (core/patch/find_intersections.h; (i, i): triangle i is degenerate). Only
// pairs with at least one index >= first_checked are tested, so a ring of context triangles
// can sit before the ones under test.
std::vector<std::pair<int, int>> find_self_intersections(
    const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles,
    int first_checked = 0);

// All intersecting face pairs of a mesh ((i, i): face i is degenerate). Once *cancel is true
// it throws Cancelled.
std::vector<std::pair<int, int>> find_self_intersections(const Mesh& mesh,
                                                         const std::atomic<bool>* cancel = nullptr);

// One intersecting pair of the output around a patch.
struct PatchIntersection {
  int patch_face = -1;         // a face of the patch
  int other = -1;              // another patch face, or a kept base face (other_is_base)
  bool other_is_base = false;  // other == patch_face: the patch face is degenerate
};

// The patch against itself and against the kept base faces near it, decided exactly: every
// pair that makes the output self-intersect there. With `query` the nearby faces come from
// its BVH (cost bounded by the text region); without it, from a scan of every face box.
// `cut`: searched in halves side by side (find_intersections), for a caller with a core free.
std::vector<PatchIntersection> find_patch_intersections(const Mesh& base, const TextPatch& patch,
                                                        const SurfaceQuery* query = nullptr,
                                                        bool cut = false);

// The pairs of a merged patch whose faces belong to different parts (part_of_face: one per
// patch face, e.g. the item or the glyph group it came from), each part already checked by
// find_patch_intersections: where separately built parts meet.
std::vector<PatchIntersection> find_patch_parts_meeting(const Mesh& base, const TextPatch& patch,
                                                        const std::vector<int>& part_of_face,
                                                        const std::atomic<bool>* cancel = nullptr);

// The number of those pairs.
int count_patch_self_intersections(const Mesh& base, const TextPatch& patch,
                                   const SurfaceQuery* query = nullptr);

}  // namespace geotext
