#include "editor/app/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace geotext::editor {

Vec3 camera_forward(const Camera& c) {
  return {-std::sin(c.yaw) * std::cos(c.pitch), -std::sin(c.pitch),
          -std::cos(c.yaw) * std::cos(c.pitch)};
}

Vec3 camera_eye(const Camera& c) { return c.target - c.distance * camera_forward(c); }

glm::dmat4 view_matrix(const Camera& c) {
  return glm::lookAt(camera_eye(c), c.target, Vec3(0, 1, 0));
}

namespace {
double ortho_half_height(const Camera& c) { return c.distance * std::tan(c.fov_y / 2); }
double near_plane(const Camera& c) {
  return std::max(c.distance - 4 * c.scene_radius, c.distance * 1e-3);
}
double far_plane(const Camera& c) { return c.distance + 4 * c.scene_radius; }
}  // namespace

glm::dmat4 projection_matrix(const Camera& c, double aspect) {
  if (c.ortho) {
    double h = ortho_half_height(c), w = h * aspect;
    return glm::ortho(-w, w, -h, h, c.distance * 1e-3 - 4 * c.scene_radius, far_plane(c));
  }
  return glm::perspective(c.fov_y, aspect, near_plane(c), far_plane(c));
}

void camera_screen_axes(const Camera& c, Vec3& right, Vec3& up) {
  const Vec3 f = camera_forward(c);
  right = glm::normalize(glm::cross(f, Vec3(0, 1, 0)));
  up = glm::cross(right, f);
}

Ray cursor_ray(const Camera& c, double x, double y, double width, double height) {
  double aspect = width / std::max(height, 1.0);
  double nx = 2 * x / width - 1, ny = 1 - 2 * y / height;
  Vec3 f = camera_forward(c);
  Vec3 r, u;
  camera_screen_axes(c, r, u);
  double h = std::tan(c.fov_y / 2);
  Ray ray;
  if (c.ortho) {
    double hh = ortho_half_height(c);
    ray.origin = camera_eye(c) + r * (nx * hh * aspect) + u * (ny * hh) -
                 f * (4 * c.scene_radius);
    ray.dir = f;
  } else {
    ray.origin = camera_eye(c);
    ray.dir = glm::normalize(f + r * (nx * h * aspect) + u * (ny * h));
  }
  return ray;
}

Vec3 project_to_screen(const Camera& c, const Vec3& p, double width, double height) {
  glm::dvec4 q = projection_matrix(c, width / std::max(height, 1.0)) * view_matrix(c) *
                 glm::dvec4(p, 1.0);
  if (std::abs(q.w) < 1e-300) return {0, 0, 2};
  Vec3 ndc = Vec3(q) / q.w;
  return {(ndc.x + 1) / 2 * width, (1 - ndc.y) / 2 * height, ndc.z};
}

void orbit(Camera& c, double dx_px, double dy_px) {
  const double rad_per_px = 0.008;
  c.yaw -= dx_px * rad_per_px;
  c.pitch = std::clamp(c.pitch + dy_px * rad_per_px, -1.553, 1.553);
}

void pan(Camera& c, double dx_px, double dy_px, double viewport_height) {
  double world_per_px = 2 * c.distance * std::tan(c.fov_y / 2) / std::max(viewport_height, 1.0);
  Vec3 r, u;
  camera_screen_axes(c, r, u);
  c.target += (-dx_px * r + dy_px * u) * world_per_px;
}

void zoom_toward(Camera& c, double factor, const Vec3& toward) {
  // Scaling eye and target about `toward` keeps it at the same place on screen (the
  // direction eye -> toward does not change, and its angle to the view axis neither).
  Vec3 eye = camera_eye(c);
  Vec3 new_eye = toward + (eye - toward) * factor;
  Vec3 new_target = toward + (c.target - toward) * factor;
  c.target = new_target;
  c.distance = std::max(glm::length(new_target - new_eye), 1e-6 * c.scene_radius);
}

void frame_box(Camera& c, const BBox& box) {
  if (box.empty()) return;
  c.target = (box.min + box.max) * 0.5;
  double radius = std::max(box.diagonal() / 2, 1e-9);
  c.scene_radius = radius;
  c.distance = radius / std::sin(c.fov_y / 2) * 1.05;
}

void set_standard_view(Camera& c, StandardView v) {
  const double half_pi = 1.5707963267948966;
  c.pitch = 0;
  switch (v) {
    case StandardView::Front: c.yaw = 0; break;
    case StandardView::Back: c.yaw = 2 * half_pi; break;
    case StandardView::Left: c.yaw = -half_pi; break;
    case StandardView::Right: c.yaw = half_pi; break;
    case StandardView::Top: c.yaw = 0; c.pitch = 1.553; break;
    case StandardView::Bottom: c.yaw = 0; c.pitch = -1.553; break;
  }
}

ScaleBar scale_bar(const Camera& c, double viewport_height_px, double max_px) {
  ScaleBar bar;
  if (!(viewport_height_px > 0) || !(max_px > 0)) return bar;
  // Both projections show 2 d tan(fov / 2) of the target's plane over the viewport height.
  const double per_px = 2 * ortho_half_height(c) / viewport_height_px;
  const double most = max_px * per_px;
  const double decade = std::pow(10.0, std::floor(std::log10(most)));
  for (double step : {5.0, 2.0, 1.0})
    if (step * decade <= most) {
      bar.length = step * decade;
      break;
    }
  bar.pixels = bar.length / per_px;
  return bar;
}

}  // namespace geotext::editor
