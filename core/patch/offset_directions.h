// Offset directions that do not fold (docs/ARCHITECTURE.md, "Offset direction field").
// Moving every point of the text along its own vertex normal by d turns faces over wherever
// |d| exceeds the local radius of curvature, which on a scanned surface is the size of its
// noise. The offset instead follows the surface normal smoothed at the scale of |d|: the
// area-weighted face normals are diffused over the faces within a few radii of the text, a
// Gaussian of standard deviation about radius / 2, and read at each point of the text through
// a small kernel, so the offset surface keeps the relief of the positions (they are not
// moved) while its directions vary slowly enough not to fold.
#pragma once

#include <array>
#include <vector>

#include "core/base/index_map.h"
#include "core/geodesic/mesh_geometry.h"

namespace geotext {

struct SmoothNormalsOptions {
  double radius = 0.0;       // smoothing radius, mesh units; 0 gives the plain vertex normals
  int max_iterations = 600;  // diffusion steps at most (cost: steps x faces near the text)
};

// Face normals diffused over the faces within about 2 x radius of `faces` (measured over the
// surface, centroid to centroid, with twice the longest edge of `faces` to spare); the surface
// beyond takes no part, so the far side of a thin part never does, and the cost follows the
// text, not the mesh's largest face. `normal` per face reached (area-weighted, not unit); `local` maps a
// base face to its index there, `adjacent` gives each reached face's neighbours across its
// edges by that index (-1: no neighbour, or one not reached), in geom.neighbor's order.
struct SmoothedNormals {
  IndexMap local;  // base face -> index into normal and adjacent
  std::vector<Vec3> normal;
  std::vector<std::array<int, 3>> adjacent;
};
SmoothedNormals smooth_face_normals(const MeshGeometry& geom, const std::vector<int>& faces,
                                    const SmoothNormalsOptions& options);

// The smoothed field at `point` on base face `face`: the diffused normals of the faces within
// `kernel` of the point (distance to the triangle), weighted by area x (1 - (r / kernel)^2)^2
// (faces outside the diffusion take their own normal). The weights fall to zero at the
// kernel's edge, so the field is continuous across edges and does not inherit the
// triangulation: values at the vertices interpolated linearly vary across a needle face as
// fast as its corners differ, over its short width, which folds walls standing on it. Unit.
Vec3 smoothed_normal_at(const MeshGeometry& geom, const SmoothedNormals& field, int face,
                        const Vec3& point, double kernel);

// The same at many points (points[i] on base face faces[i]), equal to one call per point:
// the faces around each point are walked by the field's own indices, without a hash lookup
// or an allocation per face.
std::vector<Vec3> smoothed_normals_at(const MeshGeometry& geom, const SmoothedNormals& field,
                                      const std::vector<int>& faces, const std::vector<Vec3>& points,
                                      double kernel);

}  // namespace geotext
