#include "editor/app/captcha_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geodesic/trace_geodesic.h"

namespace geotext::editor {
namespace {

constexpr double kPi = 3.14159265358979323846;
double radians(double deg) { return deg * kPi / 180.0; }

double angle_deg(const Vec3& a, const Vec3& b) {
  const double c = glm::dot(a, b) / (glm::length(a) * glm::length(b));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
}

Vec3 perpendicular(const Vec3& n) {
  const Vec3 a = std::abs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  return glm::normalize(glm::cross(n, a));
}

// The straightest geodesic from p along world direction `dir` (projected onto p's face);
// nullopt when it stops before `length` (a boundary, a face it cannot cross).
std::optional<TraceResult> trace_along(const MeshGeometry& geom, const SurfacePoint& p,
                                       const Vec3& dir, double length) {
  const Vec2 d = to_face(geom, p.face, dir);
  if (!(glm::length(d) > 1e-12)) return std::nullopt;
  TraceResult r = trace_geodesic(geom, p, d, length);
  if (r.hit_boundary || r.hit_step_limit || r.hit_degenerate_face ||
      r.remaining_length > 1e-9 * length)
    return std::nullopt;
  return r;
}

ProjectCurvePoint curve_point(const MeshGeometry& geom, const SurfacePoint& p) {
  ProjectCurvePoint c;
  c.face = p.face;
  c.bary = p.bary;
  c.position = position(geom, p);
  return c;
}

// True when the first surface hit on the way from the eye to q (a surface point) is q
// itself, within `tol` mesh units.
bool visible(const SurfaceQuery& query, const Vec3& eye, const Vec3& q, double tol) {
  const double dist = glm::length(q - eye);
  const auto hit = query.pick(eye, q - eye, 1.0);
  return !hit || hit->distance >= 1.0 - tol / dist;
}

glm::dvec3 hsv(double h_deg, double s, double v) {
  const double h = std::fmod(h_deg, 360.0) / 60.0;
  const double c = v * s, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = v - c;
  glm::dvec3 rgb = h < 1 ? glm::dvec3(c, x, 0) : h < 2 ? glm::dvec3(x, c, 0)
                 : h < 3 ? glm::dvec3(0, c, x) : h < 4 ? glm::dvec3(0, x, c)
                 : h < 5 ? glm::dvec3(x, 0, c) : glm::dvec3(c, 0, x);
  return rgb + m;
}

double distance_for_width(const Camera& cam, double world_width, double fraction, int width,
                          int height) {
  const double aspect = double(width) / std::max(height, 1);
  return world_width / (fraction * 2.0 * std::tan(cam.fov_y / 2) * aspect);
}

}  // namespace

Vec3 smooth_normal(const MeshGeometry& geom, const SurfacePoint& p) {
  const auto& c = geom.corners[p.face];
  const Vec3 n = p.bary[0] * geom.vertex_normals[c[0]] + p.bary[1] * geom.vertex_normals[c[1]] +
                 p.bary[2] * geom.vertex_normals[c[2]];
  const double len = glm::length(n);
  return len > 1e-12 ? n / len : geom.frames[p.face].n;
}

Vec3 region_normal(const PipelineMesh& mesh, const SurfacePoint& p, double radius) {
  const MeshGeometry& geom = mesh.geometry;
  const Vec3 own = smooth_normal(geom, p), q = position(geom, p);
  BBox box;
  box.extend(q - Vec3(radius));
  box.extend(q + Vec3(radius));
  std::vector<int> faces;
  mesh.query.faces_in_box(box, faces);
  Vec3 sum(0.0);
  for (int f : faces)
    if (glm::dot(geom.frames[f].n, own) > 0.0) sum += geom.face_area[f] * geom.frames[f].n;
  const double len = glm::length(sum);
  return len > 0.0 ? sum / len : own;
}

CaptchaSurface make_captcha_surface(const MeshGeometry& geom) {
  CaptchaSurface s;
  s.cumulative_area.resize(geom.face_area.size());
  double sum = 0.0;
  for (size_t f = 0; f < geom.face_area.size(); ++f) s.cumulative_area[f] = sum += geom.face_area[f];
  s.diagonal = glm::length(geom.bbox.max - geom.bbox.min);
  return s;
}

std::optional<CaptchaScene> draw_captcha_scene(const PipelineMesh& mesh,
                                               const CaptchaSurface& surface, CaptchaRng& rng,
                                               const std::string& word, const std::string& font,
                                               double width_em, const CaptchaLimits& limits,
                                               int width, int height, std::string* why) {
  const MeshGeometry& geom = mesh.geometry;
  auto fail = [&](const char* reason) -> std::optional<CaptchaScene> {
    if (why) *why = reason;
    return std::nullopt;
  };
  if (surface.cumulative_area.empty() || !(surface.cumulative_area.back() > 0.0))
    return fail("the mesh has no area");
  // Every draw below happens in this order whatever the outcome, one statement each (the
  // order in which function arguments are evaluated is unspecified).
  const double pick = uniform(rng, 0.0, surface.cumulative_area.back());
  const double r1 = uniform01(rng), r2 = uniform01(rng);
  const double tilt = radians(uniform(rng, 0.0, limits.max_tilt_deg));
  const double azimuth = uniform(rng, 0.0, 2.0 * kPi);
  const double roll = radians(uniform(rng, -limits.max_roll_deg, limits.max_roll_deg));
  const double size = surface.diagonal * uniform(rng, limits.min_size, limits.max_size);
  const double bend = uniform(rng, -0.08, 0.08);
  const double fraction = uniform(rng, limits.min_width, limits.max_width);
  const bool dynamic = coin(rng);
  const bool emboss = coin(rng);
  const double depth = uniform(rng, 0.08, 0.14);

  const auto it = std::upper_bound(surface.cumulative_area.begin(),
                                   surface.cumulative_area.end(), pick);
  SurfacePoint p;
  p.face = std::min<int>(static_cast<int>(it - surface.cumulative_area.begin()), geom.num_faces - 1);
  const double s1 = std::sqrt(r1);  // uniform over the triangle
  p.bary = {1.0 - s1, s1 * (1.0 - r2), s1 * r2};
  p = classify(geom, p);
  if (geom.face_degenerate[p.face]) return fail("a degenerate face");
  const Vec3 n = smooth_normal(geom, p);
  const Vec3 centre = position(geom, p);

  // The eye direction: the normal tilted toward a random side.
  const Vec3 b1 = perpendicular(n), b2 = glm::cross(n, b1);
  const Vec3 v = glm::normalize(n * std::cos(tilt) +
                                (b1 * std::cos(azimuth) + b2 * std::sin(azimuth)) * std::sin(tilt));
  const double pitch = std::asin(std::clamp(v.y, -1.0, 1.0));
  if (std::abs(pitch) > radians(limits.max_pitch_deg))
    return fail("the surface faces too far up or down");
  CaptchaScene scene;
  Camera& cam = scene.camera;
  cam.yaw = std::atan2(v.x, v.z);
  cam.pitch = pitch;
  cam.target = centre;
  cam.scene_radius = 0.5 * surface.diagonal;

  // The text runs along screen right on the surface (T x N = n: it then stands upright,
  // docs/ARCHITECTURE.md conventions), turned a little.
  Vec3 right, up;
  camera_screen_axes(cam, right, up);
  Vec3 T = right - glm::dot(right, n) * n;
  if (glm::length(T) < 0.3) return fail("the surface is seen edge-on");
  T = glm::normalize(T);
  T = glm::normalize(T * std::cos(roll) + glm::cross(n, T) * std::sin(roll));
  const Vec3 N = glm::cross(n, T);

  const double text_width = size * width_em;
  const double half = 0.5 * text_width * 1.15 + 0.25 * size;  // room for shifted glyphs
  const auto left = trace_along(geom, p, -T, half);
  const auto right_end = left ? trace_along(geom, p, T, half) : std::nullopt;
  if (!right_end) return fail("the curve leaves the mesh");
  // The region the glyphs will cover: the curve's two halves, its bend and, above them, the
  // height of a letter (the text stands on the N side of the curve).
  std::vector<SurfacePoint> samples = left->path.points;
  samples.insert(samples.end(), right_end->path.points.begin(), right_end->path.points.end());
  SurfacePoint mid = p;
  if (std::abs(bend) * text_width > 1e-6 * size) {
    const auto b = trace_along(geom, p, bend > 0 ? N : -N, std::abs(bend) * text_width);
    if (!b) return fail("the curve leaves the mesh");
    mid = b->end;
    samples.insert(samples.end(), b->path.points.begin(), b->path.points.end());
  }
  const SurfacePoint* feet[] = {&left->end, &p, &right_end->end};
  for (const SurfacePoint* q : feet) {
    const auto rise = trace_along(geom, *q, N, 0.8 * size);
    if (!rise) return fail("the letters would leave the mesh");
    samples.insert(samples.end(), rise->path.points.begin(), rise->path.points.end());
  }
  cam.distance = distance_for_width(cam, text_width, fraction, width, height);
  const Vec3 eye = camera_eye(cam);
  for (const SurfacePoint& q : samples) {
    const Vec3 qp = position(geom, q);
    if (angle_deg(eye - qp, region_normal(mesh, q, 0.25 * size)) > limits.max_view_angle_deg)
      return fail("the surface bends away from the view");
    if (!visible(mesh.query, eye, qp, 0.05 * size)) return fail("another part hides the region");
  }

  ProjectItem& item = scene.item;
  item.text = word;
  item.font = font;
  item.size = size;
  item.mapping = dynamic ? Mapping::Dynamic : Mapping::Static;
  item.offset = (emboss ? 1.0 : -1.0) * depth * size;
  item.align = Align::Center;
  item.curve = {curve_point(geom, left->end), curve_point(geom, mid),
                curve_point(geom, right_end->end)};
  scene.width_fraction = fraction;
  scene.look = draw_captcha_look(rng);
  return scene;
}

CaptchaLook draw_captcha_look(CaptchaRng& rng) {
  CaptchaLook look;
  const bool dark = coin(rng);
  const double grey = dark ? uniform(rng, 0.06, 0.22) : uniform(rng, 0.78, 0.94);
  for (int k = 0; k < 3; ++k) look.background[k] = std::clamp(grey + uniform(rng, -0.03, 0.03), 0.0, 1.0);
  const double hue = uniform(rng, 0.0, 360.0);
  const double base_s = uniform(rng, 0.05, 0.35);
  const double base_v = uniform(rng, 0.55, 0.8);
  look.base_color = hsv(hue, base_s, base_v);
  const double text_hue = hue + uniform(rng, 100.0, 260.0);
  const double text_s = uniform(rng, 0.55, 0.9);
  const double text_v = uniform(rng, 0.75, 0.98);
  look.text_color = hsv(text_hue, text_s, text_v);
  for (int k = 0; k < 3; ++k) look.light_color[k] = 1.0 - uniform(rng, 0.0, 0.15);
  look.light_color /= std::max({look.light_color.x, look.light_color.y, look.light_color.z});
  look.key_offset.x = uniform(rng, -0.6, 0.6);
  look.key_offset.y = uniform(rng, 0.1, 0.8);
  look.key_offset.z = uniform(rng, -0.3, 0.5);
  return look;
}

namespace {

// Glyph origins and box corners: the points that bound what the reader must see.
std::vector<Vec3> text_points(const MappedText& text) {
  std::vector<Vec3> pts;
  for (const MappedGlyph& g : text.glyphs) {
    pts.push_back(g.origin_position);
    pts.insert(pts.end(), g.box.begin(), g.box.end());
  }
  return pts;
}

}  // namespace

void fit_captcha_camera(CaptchaScene& scene, const MappedText& text, int width, int height) {
  Camera& cam = scene.camera;
  const std::vector<Vec3> pts = text_points(text);
  if (pts.empty()) return;
  Vec3 right, up;
  camera_screen_axes(cam, right, up);
  double r0 = std::numeric_limits<double>::infinity(), r1 = -r0, u0 = r0, u1 = -r0;
  for (const Vec3& q : pts) {
    const double r = glm::dot(q - cam.target, right), u = glm::dot(q - cam.target, up);
    r0 = std::min(r0, r), r1 = std::max(r1, r), u0 = std::min(u0, u), u1 = std::max(u1, u);
  }
  cam.target += right * (0.5 * (r0 + r1)) + up * (0.5 * (u0 + u1));
  cam.distance = distance_for_width(cam, r1 - r0, scene.width_fraction, width, height);
}

CaptchaViewCheck check_captcha_view(const PipelineMesh& mesh, const CaptchaScene& scene,
                                    const MappedText& text, const CaptchaLimits& limits,
                                    int width, int height) {
  CaptchaViewCheck check;
  auto fail = [&](std::string reason) {
    check.ok = false;
    check.reason = std::move(reason);
    return check;
  };
  if (text.glyphs.empty()) return fail("no glyph was laid out");
  for (const MappedGlyph& g : text.glyphs) {
    if (g.hit_boundary) return fail("glyph '" + g.text + "' reaches the mesh boundary");
    if (g.trace_stopped || g.outline_failed) return fail("glyph '" + g.text + "' lost part of its outline");
    if (g.self_intersecting || g.colliding) return fail("glyph '" + g.text + "' overlaps itself or another");
  }
  const Camera& cam = scene.camera;
  const Vec3 eye = camera_eye(cam);
  const double mx = limits.margin * width, my = limits.margin * height;
  const double tol = 0.05 * text.scale;
  double previous_x = -std::numeric_limits<double>::infinity();
  for (const MappedGlyph& g : text.glyphs) {
    const Vec3 o = project_to_screen(cam, g.origin_position, width, height);
    if (!(o.x > previous_x)) return fail("the text does not run left to right on screen");
    previous_x = o.x;
    const Vec3 top = project_to_screen(cam, g.origin_position + 0.5 * text.scale * g.N, width, height);
    if (!(top.y < o.y)) return fail("glyph '" + g.text + "' is not upright on screen");
    std::vector<Vec3> pts(g.box.begin(), g.box.end());
    pts.push_back(g.origin_position);
    for (const Vec3& q : pts) {
      const Vec3 s = project_to_screen(cam, q, width, height);
      if (!(s.z > -1 && s.z < 1 && s.x >= mx && s.x <= width - mx && s.y >= my && s.y <= height - my))
        return fail("the text is not fully in frame");
      const SnapResult on = mesh.query.closest_point(q);
      const double a = angle_deg(eye - on.position, region_normal(mesh, on.point, 0.25 * text.scale));
      check.max_view_angle_deg = std::max(check.max_view_angle_deg, a);
      if (a > limits.max_view_angle_deg) return fail("the text is seen too obliquely");
      if (!visible(mesh.query, eye, on.position, tol)) return fail("another part hides the text");
    }
  }
  check.ok = true;
  return check;
}

}  // namespace geotext::editor
