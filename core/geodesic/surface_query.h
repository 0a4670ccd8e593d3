// Ray picking and closest-point queries on a mesh, backed by an Embree 3 BVH (the one file
// that speaks Embree). Built once per mesh; the queries are const and thread-safe, so the
// scene can be built on a worker thread and queried from any thread afterwards.
// Embree works in float; every hit is refined in double against the hit triangle, so the
// returned SurfacePoint is exact to double precision on that face.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "core/geodesic/surface_point.h"
#include "core/mesh/mesh.h"

namespace geotext {

// A ray hit: where on the surface, and how far along the ray.
struct PickHit {
  SurfacePoint point;     // face and barycentrics in face_corners() order
  Vec3 position{0.0};     // the surface point in mesh coordinates
  double distance = 0.0;  // along the ray, in units of |dir| (dir need not be unit)
};

// The surface point closest to a query point.
struct SnapResult {
  SurfacePoint point;     // face and barycentrics in face_corners() order
  Vec3 position{0.0};     // the closest surface point in mesh coordinates
  double distance = 0.0;  // Euclidean distance from the query point, mesh units
};

class SurfaceQuery {
 public:
  // Copies the mesh's triangles (the mesh may change or die afterwards) and builds the
  // BVH. Throws InputError when the mesh has no faces.
  explicit SurfaceQuery(const Mesh& mesh);
  ~SurfaceQuery();
  SurfaceQuery(SurfaceQuery&&) noexcept;
  SurfaceQuery& operator=(SurfaceQuery&&) noexcept;
  SurfaceQuery(const SurfaceQuery&) = delete;
  SurfaceQuery& operator=(const SurfaceQuery&) = delete;

  // First surface hit of the ray origin + t * dir with 0 <= t <= max_t (t in units of
  // |dir|); nullopt when the ray misses. Both sides of a face are hit.
  std::optional<PickHit> pick(Vec3 origin, Vec3 dir,
                              double max_t = std::numeric_limits<double>::infinity()) const;

  // The closest point of the surface to p (exact per triangle, in double); of triangles
  // equally close, the one with the lowest number.
  SnapResult closest_point(Vec3 p) const;

  int face_count() const;

  // Appends to `out` every face whose bounding box meets `box` (closed, in double), in
  // increasing order, found through the BVH: the cost follows the faces near the box, not
  // the mesh size.
  void faces_in_box(const BBox& box, std::vector<int>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Closest point to p on triangle (a, b, c), as barycentrics over (a, b, c). Handles
// degenerate triangles (collinear or coincident corners).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace geotext
