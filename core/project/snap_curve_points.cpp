#include "core/project/snap_curve_points.h"

#include <cmath>

#include "core/base/errors.h"
#include "core/base/format_number.h"

namespace geotext {
namespace {

// Why a stored face/bary cannot be used on this mesh, or "" when it fits.
std::string mismatch(const MeshGeometry& geom, const ProjectCurvePoint& p, double tolerance,
                     SurfacePoint& out, Vec3& out_position) {
  if (p.face < 0) return "no face given";
  if (p.face >= geom.num_faces)
    return "face " + std::to_string(p.face) + " does not exist (the mesh has " +
           std::to_string(geom.num_faces) + " faces)";
  const Vec3& b = p.bary;
  if (std::abs(b.x + b.y + b.z - 1.0) > 1e-6 || b.x < -1e-9 || b.y < -1e-9 || b.z < -1e-9)
    return "its barycentrics are not in the face (they must be >= 0 and sum to 1)";
  SurfacePoint sp;
  sp.face = p.face;
  sp.bary = b / (b.x + b.y + b.z);
  sp = classify(geom, sp);
  Vec3 pos = position(geom, sp);
  double off = glm::length(pos - p.position);
  if (!(off <= tolerance))
    return "face " + std::to_string(p.face) + " at its barycentrics is " + format_number(off) +
           " from its stored position (the mesh changed)";
  out = sp;
  out_position = pos;
  return "";
}

}  // namespace

SnapCurveResult snap_curve_points(const MeshGeometry& geom, const SurfaceQuery& query,
                                  const std::vector<ProjectCurvePoint>& points,
                                  const SnapOptions& opt) {
  const double diag = geom.bbox.diagonal();
  const double tolerance = opt.position_tolerance_fraction * diag;
  const double max_distance = opt.max_distance_fraction * diag;
  SnapCurveResult result;
  for (size_t i = 0; i < points.size(); ++i) {
    const ProjectCurvePoint& p = points[i];
    SnappedPoint s;
    std::string why = mismatch(geom, p, tolerance, s.point, s.position);
    if (why.empty()) {
      s.distance = glm::length(s.position - p.position);
    } else {
      SnapResult snap = query.closest_point(p.position);
      s.point = classify(geom, snap.point);
      s.position = position(geom, s.point);
      s.distance = snap.distance;
      s.resnapped = true;
      s.reason = why;
      if (!(s.distance <= max_distance))
        throw InputError(opt.point_name(i) + " (" + format_number(p.position.x) + ", " +
                         format_number(p.position.y) + ", " + format_number(p.position.z) +
                         ") is " + format_number(s.distance) +
                         " from the surface, more than " +
                         format_number(opt.max_distance_fraction * 100) +
                         " % of the mesh's bounding-box diagonal (" + format_number(diag) +
                         "); pick a point on the mesh");
      if (p.face >= 0)
        result.warnings.push_back(opt.point_name(i) + " re-snapped from its position (" + why +
                                  "), moved " + format_number(s.distance));
    }
    result.points.push_back(std::move(s));
  }
  return result;
}

SnapCurveResult snap_positions(const MeshGeometry& geom, const SurfaceQuery& query,
                               const std::vector<Vec3>& positions, const SnapOptions& opt) {
  std::vector<ProjectCurvePoint> points(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) points[i].position = positions[i];
  return snap_curve_points(geom, query, points, opt);
}

}  // namespace geotext
