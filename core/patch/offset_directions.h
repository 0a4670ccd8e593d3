// Offset directions that do not fold (docs/ARCHITECTURE.md, "Offset direction field").
// Moving every point of the text along its own vertex normal by d turns faces over wherever
// |d| exceeds the local radius of curvature, which on a scanned surface is the size of its
// noise. The offset instead follows the surface normal smoothed at the scale of |d|: the
// area-weighted face normals are diffused over the faces within a few radii of the text, a
// Gaussian of standard deviation about radius / 2, so the offset surface keeps the relief of
// the positions (they are not moved) while its directions vary slowly enough not to fold.
#pragma once

#include <unordered_map>
#include <vector>

#include "core/geodesic/mesh_geometry.h"

namespace geotext {

struct SmoothNormalsOptions {
  double radius = 0.0;       // smoothing radius, mesh units; 0 gives the plain vertex normals
  int max_iterations = 600;  // diffusion steps at most (cost: steps x faces near the text)
};

// Unit smoothed normals at every corner of `faces` (base face indices), keyed by base vertex.
// Faces within about 2 x radius of `faces` (measured over the surface, centroid to centroid)
// take part; the surface beyond does not, so the far side of a thin part never does.
std::unordered_map<int, Vec3> smoothed_vertex_normals(const MeshGeometry& geom,
                                                      const std::vector<int>& faces,
                                                      const SmoothNormalsOptions& options);

}  // namespace geotext
