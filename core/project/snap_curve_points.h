// Turns the curve points a user gave (project face/bary/position, or bare X,Y,Z from the
// CLI) into SurfacePoints on the current mesh. A stored face/bary is trusted only when it
// fits this mesh: the face exists, the barycentrics sum to 1, and they evaluate to within a
// tolerance of the stored position; otherwise the point re-snaps from its position (so a
// project survives a re-exported mesh; docs/CLI.md "project file"). Every distance is
// reported.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/geodesic/mesh_geometry.h"
#include "core/geodesic/surface_point.h"
#include "core/geodesic/surface_query.h"
#include "core/project/project.h"

namespace geotext {

struct SnapOptions {
  double max_distance_fraction = 0.05;  // of the bbox diagonal: farther is an InputError
  double position_tolerance_fraction = 1e-6;  // of the bbox diagonal: face/bary vs position
  // Names point i in messages, e.g. "items[0].curve[3]" or "--curve point 4".
  std::function<std::string(size_t)> point_name = [](size_t i) {
    return "curve point " + std::to_string(i + 1);
  };
};

struct SnappedPoint {
  SurfacePoint point;     // on the current mesh, classified (vertex/edge/face)
  Vec3 position{0.0};     // its world position
  double distance = 0.0;  // from the given position, mesh units
  bool resnapped = false; // true when a stored face/bary was discarded (or none was given)
  std::string reason;     // why it was re-snapped ("" if kept)
};

struct SnapCurveResult {
  std::vector<SnappedPoint> points;
  std::vector<std::string> warnings;  // one per stored face/bary that did not fit the mesh
};

// Snaps every point. Throws InputError naming the point when it lies farther than
// max_distance_fraction * bbox diagonal from the surface.
SnapCurveResult snap_curve_points(const MeshGeometry& geom, const SurfaceQuery& query,
                                  const std::vector<ProjectCurvePoint>& points,
                                  const SnapOptions& opt = {});

// Bare positions (CLI --curve): every point is snapped from its position.
SnapCurveResult snap_positions(const MeshGeometry& geom, const SurfaceQuery& query,
                               const std::vector<Vec3>& positions, const SnapOptions& opt = {});

}  // namespace geotext
