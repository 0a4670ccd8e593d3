// Vertices whose whole fan of triangles is shown free of intersections at once, so that the
// exact pair check (core/patch/find_intersections.h) can pass over every pair of triangles
// sharing such a vertex (docs/ARCHITECTURE.md, "Output checks").
//
// Around a vertex v of a smooth or flat surface, the triangles' projections along one axis are
// wedges at v that follow one another without overlapping. When every triangle keeps its
// orientation in that projection (the projection is one-to-one on each) and the wedges, taken
// in their order around v, turn exactly once around it (a closed fan) or less than once (an
// open fan), two of the triangles can only meet where their projections do: at v, or along
// the spoke two consecutive wedges share, whose only preimage in either triangle is their
// shared edge. Dropping a coordinate is exact and the turns are CGAL's filtered exact 2D
// orientations, so the answer is exact: one walk around the vertex settles what would take a
// pair test for each of its pairs of triangles.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/base/types.h"

namespace geotext {

// Per position: 1 when the triangles using it as a corner (those with usable[t] != 0) meet
// each other only at it and along the edges they share, as shown above; 0 when that is not
// shown (fewer than two triangles, a corner used twice by one of them, not one chain of
// triangles around it, a triangle turned over or edge-on in the projection, or a fan turning
// around more than once), which leaves its pairs to the pair test.
std::vector<uint8_t> separated_fans(const std::vector<Vec3>& positions,
                                    const std::vector<std::array<int, 3>>& triangles,
                                    const std::vector<uint8_t>& usable);

}  // namespace geotext
