// Planar tests behind self-intersection (GeoText paper §4.1) and collision (§4.2) avoidance,
// done in charts true to the surface (the curve's development, develop_curve.h; the log map
// at a glyph origin). Collisions use an exact separating-axis test on convex polygons: the
// paper's corner-in-box winding test misses two boxes that cross without a corner inside.
#pragma once

#include <array>
#include <vector>

#include "core/base/types.h"
#include "core/geodesic/mesh_geometry.h"
#include "core/layout/map_glyph.h"
#include "core/layout/mapped_text.h"

namespace geotext {

// Closed planar polylines of a glyph's contours: each segment's control points (indexed
// into `points`) evaluated as a planar Bézier at `samples` uniform steps (lines: 1 step).
std::vector<std::vector<Vec2>> chart_outline(const GlyphSkeleton& skeleton,
                                             const std::vector<Vec2>& points, int samples);

// Number of proper crossings between the edges of a set of closed polylines (adjacent edges
// of the same polyline excluded). Crossings present in the em-space outline already (fonts
// with overlapping contours) are compared against by the caller.
int count_crossings(const std::vector<std::vector<Vec2>>& polylines);

// Number of proper crossings between the pieces of mapped contours on the surface, each pair
// of consecutive points tested in the layout of the face they share (adjacent pieces of the
// same contour excluded). Outlines that do not cross in the font but cross here are folded
// by the mapping: straightest geodesics from one frame can cover the surface twice over a
// relief whose bumps are sharper than the glyph is large.
int count_surface_crossings(const MeshGeometry& geom, const std::vector<MappedContour>& contours);

// Number of places where closed polylines turn back on themselves: runs of points whose
// incoming and outgoing directions (to the nearest points at least `min_chord` away) have a
// cosine below `cos_limit`. A glyph's sharp corners count in the font too; a place that
// turns back on the surface where the font does not is the tip of a spike the mapping made
// (an outline run out and back along itself), whose walls stand back to back.
int count_turnbacks(const std::vector<std::vector<Vec2>>& polylines, double cos_limit, double min_chord);
int count_surface_turnbacks(const MeshGeometry& geom, const std::vector<MappedContour>& contours,
                            double cos_limit, double min_chord);

// How far convex polygons a and b (CCW or CW) overlap: the least overlap of their
// projections on the separating axis candidates (the edge normals of both), negative when
// an axis separates them (by that much along it). -infinity when either has fewer than 3
// points. Boxes overlapping by no more than a tolerance only touch. The depth changes
// continuously as the polygons move, which lets a search for the place where they come apart
// interpolate instead of halving (search_shift.h).
double convex_overlap_depth(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

// The convex hull of a point set, counter-clockwise, without collinear points (CGAL's
// convex_hull_2 with exact predicates).
std::vector<Vec2> convex_hull(const std::vector<Vec2>& points);

}  // namespace geotext
