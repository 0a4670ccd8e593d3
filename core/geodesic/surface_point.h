// A point on the mesh surface, and paths made of them (docs/ARCHITECTURE.md, "The data").
// Every point the pipeline produces is a SurfacePoint; positions are derived, not stored.
#pragma once

#include <vector>

#include "core/base/types.h"

namespace geotext {

// Where a surface point lies exactly, classified with length-based tolerances.
enum class SurfacePointKind { Face, Edge, Vertex };

struct SurfacePoint {
  int face = -1;           // face index in the mesh
  Vec3 bary{1.0, 0.0, 0.0};  // barycentrics in face_corners() order, sum 1, each >= 0
  SurfacePointKind kind = SurfacePointKind::Face;  // exact classification, when known
  int element = -1;        // corner slot (Vertex) or edge slot (Edge) within `face`
};

// An ordered list of surface points where consecutive points share a face, so the path
// lies exactly on the mesh and crosses edges at explicit points.
struct SurfacePath {
  std::vector<SurfacePoint> points;
  bool closed = false;  // true when the last point connects back to the first
};

}  // namespace geotext
