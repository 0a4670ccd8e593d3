// Exact triangle-pair intersection tests over an indexed triangle soup, with CGAL's exact
// predicates (Exact_predicates_inexact_constructions_kernel) and the rules of
// CGAL::Polygon_mesh_processing::self_intersections, so that what this finds is what an
// independent exact check of the written file finds (docs/ARCHITECTURE.md, "Output checks"):
// - two triangles sharing an edge intersect only when they fold flat onto each other
//   (coplanar, the opposite corners on the same side of the edge);
// - sharing one vertex, when the edge opposite it in either meets the other triangle;
// - sharing nothing, when they meet at all (touching included);
// - a degenerate (collinear) triangle is an intersection by itself, reported as (i, i).
// Shared means the same vertex index; coincident vertices with different indices meet.
#pragma once

#include <array>
#include <atomic>
#include <utility>
#include <vector>

#include "core/base/types.h"

namespace geotext {

// Pairs (i, j), i <= j, of intersecting triangles, sorted. Triangles [0, first_tested) are
// context: pairs of two context triangles are not tested, and degenerate context triangles
// are skipped (they cannot be tested; the base mesh's own defects are not ours to report).
// Candidates come from CGAL's box_intersection_d, so the cost follows the overlapping boxes.
// Once *cancel is true the search throws Cancelled (core/base/errors.h). With `cut`, a
// patch and its context of a few hundred boxes or more are searched in two halves side by
// side, for a caller that leaves a core free (a text built in one piece); the pairs are the
// same either way.
std::vector<std::pair<int, int>> find_intersections(const std::vector<Vec3>& positions,
                                                    const std::vector<std::array<int, 3>>& triangles,
                                                    int first_tested = 0,
                                                    const std::atomic<bool>* cancel = nullptr,
                                                    bool cut = false);

// Pairs (i, j), i < j, of intersecting triangles of different groups (group[i] != group[j]),
// sorted: the meeting of separately checked parts, each already tested against itself.
// Degenerate triangles are skipped (each part's own test reports them).
std::vector<std::pair<int, int>> find_intersections_across(const std::vector<Vec3>& positions,
                                                           const std::vector<std::array<int, 3>>& triangles,
                                                           const std::vector<int>& group,
                                                           const std::atomic<bool>* cancel = nullptr);

}  // namespace geotext
