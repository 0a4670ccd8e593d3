// Embree 3 wrapper: the BVH holds float copies of the triangles, and every hit is refined
// in double against our own copy of the hit triangle, so results do not depend on float
// rounding beyond which face was found.
#include "core/geodesic/surface_query.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/base/conventions.h"
#include "core/base/errors.h"

namespace geotext {

struct SurfaceQuery::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Vec3> points;                 // vertex positions, double
  std::vector<std::array<int, 3>> corners;  // per primitive, face_corners() order
  std::vector<int> face_of_prim;            // primitive id -> mesh face index
  // Embree's vertex buffer, shared: x y z per vertex and one float more, so that the last
  // vertex can be read with one 16-byte load (rtcSetSharedGeometryBuffer's padding rule).
  // The index buffer is `corners` itself.
  std::vector<float> vertex_floats;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
  std::array<Vec3, 3> triangle(unsigned prim) const {
    const auto& c = corners[prim];
    return {points[c[0]], points[c[1]], points[c[2]]};
  }
};

namespace {

[[noreturn]] void embree_failed(RTCDevice device, const char* what) {
  RTCError err = rtcGetDeviceError(device);
  throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                           std::to_string(static_cast<int>(err)) + ")");
}

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b, double& t) {
  Vec3 ab = b - a;
  double len2 = glm::dot(ab, ab);
  t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Snaps a point lying within kSnapRelativeTolerance * (longest edge) of a corner or an
// edge onto it and records the classification (conventions.h: length-based tolerance).
SurfacePoint classify(int face, Vec3 bary, const std::array<Vec3, 3>& tri) {
  double longest = std::max({glm::length(tri[1] - tri[0]), glm::length(tri[2] - tri[1]),
                             glm::length(tri[0] - tri[2])});
  double tol = kSnapRelativeTolerance * longest;
  SurfacePoint sp;
  sp.face = face;
  Vec3 pos = bary.x * tri[0] + bary.y * tri[1] + bary.z * tri[2];
  for (int i = 0; i < 3; ++i) {
    if (glm::length(pos - tri[i]) <= tol) {
      sp.bary = Vec3(0.0);
      sp.bary[i] = 1.0;
      sp.kind = SurfacePointKind::Vertex;
      sp.element = i;
      return sp;
    }
  }
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3, k = (i + 2) % 3;  // edge slot i runs corner i -> corner j
    double t = 0.0;
    Vec3 q = closest_on_segment(pos, tri[i], tri[j], t);
    if (glm::length(pos - q) <= tol) {
      sp.bary = Vec3(0.0);
      sp.bary[i] = 1.0 - t;
      sp.bary[j] = t;
      sp.bary[k] = 0.0;
      sp.kind = SurfacePointKind::Edge;
      sp.element = i;
      return sp;
    }
  }
  sp.bary = bary;
  return sp;
}

Vec3 clamp_bary(Vec3 b) {
  b = glm::max(b, Vec3(0.0));
  double s = b.x + b.y + b.z;
  return s > 0.0 ? b / s : Vec3(1.0, 0.0, 0.0);
}

struct ClosestState {
  const std::vector<Vec3>* points;
  const std::vector<std::array<int, 3>>* corners;
  Vec3 p;
  double best_dist2;
  unsigned best_prim;
  Vec3 best_bary;
};

bool closest_callback(RTCPointQueryFunctionArguments* args) {
  auto* st = static_cast<ClosestState*>(args->userPtr);
  const auto& c = (*st->corners)[args->primID];
  const auto& pts = *st->points;
  std::array<Vec3, 3> tri{pts[c[0]], pts[c[1]], pts[c[2]]};
  Vec3 b = closest_point_on_triangle(st->p, tri[0], tri[1], tri[2]);
  Vec3 q = b.x * tri[0] + b.y * tri[1] + b.z * tri[2];
  double d2 = glm::dot(q - st->p, q - st->p);
  // Of triangles equally near (a point on a shared edge), the lowest-numbered: the answer
  // does not depend on the order the tree visits them in.
  if (d2 > st->best_dist2 || (d2 == st->best_dist2 && args->primID > st->best_prim)) return false;
  st->best_dist2 = d2;
  st->best_prim = args->primID;
  st->best_bary = b;
  // Shrink the search ball; the float radius is rounded up so that a triangle at exactly
  // the current distance is still visited and compared in double.
  float r = static_cast<float>(std::sqrt(d2));
  args->query->radius = std::nextafter(r, std::numeric_limits<float>::infinity());
  return true;
}

struct BoxState {
  const std::vector<Vec3>* points;
  const std::vector<std::array<int, 3>>* corners;
  const std::vector<int>* face_of_prim;
  BBox box;
  std::vector<int>* out;
};

// Embree visits every primitive whose node lies within the query ball around the box's
// centre; the exact box test is ours, in double.
bool box_callback(RTCPointQueryFunctionArguments* args) {
  auto* st = static_cast<BoxState*>(args->userPtr);
  const auto& c = (*st->corners)[args->primID];
  const auto& pts = *st->points;
  Vec3 lo = glm::min(pts[c[0]], glm::min(pts[c[1]], pts[c[2]]));
  Vec3 hi = glm::max(pts[c[0]], glm::max(pts[c[1]], pts[c[2]]));
  if (glm::all(glm::lessThanEqual(lo, st->box.max)) && glm::all(glm::lessThanEqual(st->box.min, hi)))
    st->out->push_back((*st->face_of_prim)[args->primID]);
  return false;
}

}  // namespace

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Ericson, Real-Time Collision Detection §5.1.5, with a segment fallback when the
  // triangle is degenerate (its Voronoi regions are then undefined).
  Vec3 ab = b - a, ac = c - a, ap = p - a;
  double scale = std::max({glm::dot(ab, ab), glm::dot(ac, ac), glm::dot(c - b, c - b)});
  Vec3 n = glm::cross(ab, ac);
  if (!(glm::dot(n, n) > 1e-24 * scale * scale)) {
    std::array<Vec3, 3> tri{a, b, c};
    Vec3 best_b(1.0, 0.0, 0.0);
    double best = glm::dot(ap, ap);
    for (int i = 0; i < 3; ++i) {
      int j = (i + 1) % 3;
      double t = 0.0;
      Vec3 q = closest_on_segment(p, tri[i], tri[j], t);
      double d2 = glm::dot(q - p, q - p);
      if (d2 < best) {
        best = d2;
        best_b = Vec3(0.0);
        best_b[i] = 1.0 - t;
        best_b[j] = t;
      }
    }
    return best_b;
  }
  double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  Vec3 bp = p - b;
  double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  Vec3 cp = p - c;
  double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  double denom = 1.0 / (va + vb + vc);
  double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

SurfaceQuery::SurfaceQuery(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.points.resize(mesh.n_vertices());
  m.vertex_floats.resize(3 * mesh.n_vertices() + 1, 0.0f);
  for (auto v : mesh.vertices()) {
    const Vec3 p = to_glm(mesh.point(v));
    m.points[v.idx()] = p;
    for (int k = 0; k < 3; ++k) m.vertex_floats[3 * v.idx() + k] = static_cast<float>(p[k]);
  }
  m.corners.reserve(mesh.n_faces());
  m.face_of_prim.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    m.corners.push_back(face_corners(mesh, f));
    m.face_of_prim.push_back(f.idx());
  }
  if (m.corners.empty()) throw InputError("the mesh has no faces to pick or snap to");

  m.device = rtcNewDevice(nullptr);
  if (!m.device) embree_failed(nullptr, "creating the device");
  m.scene = rtcNewScene(m.device);
  // Compact: leaves hold triangle indices instead of copies of the corners, so the build
  // touches less fresh memory (the load is bound by first-touch faults); queries here are
  // clicks and snaps, a few at a time.
  rtcSetSceneFlags(m.scene, static_cast<RTCSceneFlags>(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT));
  // Embree's fast (Morton-order) build rather than its SAH build, for the scene and its one
  // geometry: a third of the time, and the tree only serves clicks, snaps and the box
  // searches of a build, which measure the same on it (docs/BENCHMARKS.md, "Loading"). Their
  // answers do not depend on the tree: ties are broken by triangle number.
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_LOW);
  // Shared buffers: no second copy of the mesh in Embree's own allocation. Corners are
  // non-negative ints, read as unsigned.
  RTCGeometry geom = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                             m.vertex_floats.data(), 0, 3 * sizeof(float), m.points.size());
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.corners.data(),
                             0, sizeof(std::array<int, 3>), m.corners.size());
  if (rtcGetDeviceError(m.device) != RTC_ERROR_NONE) {
    rtcReleaseGeometry(geom);
    embree_failed(m.device, "setting the geometry buffers");
  }
  rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_LOW);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(m.scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(m.scene);
  if (rtcGetDeviceError(m.device) != RTC_ERROR_NONE) embree_failed(m.device, "building the scene");
}

SurfaceQuery::~SurfaceQuery() = default;
SurfaceQuery::SurfaceQuery(SurfaceQuery&&) noexcept = default;
SurfaceQuery& SurfaceQuery::operator=(SurfaceQuery&&) noexcept = default;

int SurfaceQuery::face_count() const { return static_cast<int>(impl_->corners.size()); }

std::optional<PickHit> SurfaceQuery::pick(Vec3 origin, Vec3 dir, double max_t) const {
  if (!(glm::dot(dir, dir) > 0.0) || !std::isfinite(glm::dot(dir, dir))) return std::nullopt;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(origin.x);
  rh.ray.org_y = static_cast<float>(origin.y);
  rh.ray.org_z = static_cast<float>(origin.z);
  rh.ray.dir_x = static_cast<float>(dir.x);
  rh.ray.dir_y = static_cast<float>(dir.y);
  rh.ray.dir_z = static_cast<float>(dir.z);
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = static_cast<float>(max_t);
  rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  unsigned prim = rh.hit.primID;
  auto tri = impl_->triangle(prim);
  // Embree's (u, v) weigh vertices 1 and 2 of the triangle as we indexed it (our corner
  // order); refine in double with Moller-Trumbore on the same triangle.
  Vec3 bary = clamp_bary(Vec3(1.0 - rh.hit.u - rh.hit.v, rh.hit.u, rh.hit.v));
  double t = rh.ray.tfar;
  Vec3 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
  Vec3 pv = glm::cross(dir, e2);
  double det = glm::dot(e1, pv);
  if (std::abs(det) > 1e-300) {
    Vec3 tv = origin - tri[0];
    double u = glm::dot(tv, pv) / det;
    Vec3 qv = glm::cross(tv, e1);
    double v = glm::dot(dir, qv) / det;
    double td = glm::dot(e2, qv) / det;
    if (std::isfinite(u) && std::isfinite(v) && std::isfinite(td)) {
      bary = clamp_bary(Vec3(1.0 - u - v, u, v));
      t = td;
    }
  }
  PickHit hit;
  hit.point = classify(impl_->face_of_prim[prim], bary, tri);
  const Vec3& b = hit.point.bary;
  hit.position = b.x * tri[0] + b.y * tri[1] + b.z * tri[2];
  hit.distance = std::max(0.0, t);
  return hit;
}

SnapResult SurfaceQuery::closest_point(Vec3 p) const {
  ClosestState st{&impl_->points, &impl_->corners, p, std::numeric_limits<double>::infinity(), 0, Vec3(1, 0, 0)};
  RTCPointQuery q{};
  q.x = static_cast<float>(p.x);
  q.y = static_cast<float>(p.y);
  q.z = static_cast<float>(p.z);
  q.time = 0.0f;
  q.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(impl_->scene, &q, &ctx, closest_callback, &st);
  GEOTEXT_ASSERT(std::isfinite(st.best_dist2), "closest-point query visited no triangle");
  auto tri = impl_->triangle(st.best_prim);
  SnapResult r;
  r.point = classify(impl_->face_of_prim[st.best_prim], st.best_bary, tri);
  const Vec3& b = r.point.bary;
  r.position = b.x * tri[0] + b.y * tri[1] + b.z * tri[2];
  r.distance = glm::length(r.position - p);
  return r;
}

void SurfaceQuery::faces_in_box(const BBox& box, std::vector<int>& out) const {
  if (box.empty()) return;
  BoxState st{&impl_->points, &impl_->corners, &impl_->face_of_prim, box, &out};
  const Vec3 c = 0.5 * (box.min + box.max);
  RTCPointQuery q{};
  q.x = static_cast<float>(c.x);
  q.y = static_cast<float>(c.y);
  q.z = static_cast<float>(c.z);
  q.time = 0.0f;
  // The ball encloses the box; rounded up, and widened by float's spacing at the centre.
  const double slack = 4.0 * std::numeric_limits<float>::epsilon() * (glm::length(c) + 1.0);
  q.radius = std::nextafter(static_cast<float>(0.5 * box.diagonal() + slack),
                            std::numeric_limits<float>::infinity());
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  const size_t first = out.size();
  rtcPointQuery(impl_->scene, &q, &ctx, box_callback, &st);
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());  // not the tree's order
}

}  // namespace geotext
