// The editor's orbit camera: a target point, a distance and two angles (Y up), perspective
// or orthographic. GL-free math only: view/projection matrices, cursor rays, and the
// orbit / pan / zoom-to-cursor / frame / standard-view operations the input maps to.
#pragma once

#include <glm/glm.hpp>

#include "core/base/types.h"

namespace geotext::editor {

struct Camera {
  Vec3 target{0.0};       // orbit centre
  double distance = 3.0;  // eye to target
  double yaw = 0.0;       // radians about +Y; 0 looks along -Z (eye on +Z)
  double pitch = 0.0;     // radians; + looks down from above
  bool ortho = false;
  double fov_y = 0.7;     // vertical field of view, radians (perspective)
  double scene_radius = 1.0;  // sets the clip planes
};

struct Ray {
  Vec3 origin{0.0};
  Vec3 dir{0.0, 0.0, -1.0};  // unit
};

Vec3 camera_eye(const Camera& c);
Vec3 camera_forward(const Camera& c);  // unit, eye -> target
// The screen's right and up directions in the world (world +Y is up on screen).
void camera_screen_axes(const Camera& c, Vec3& right, Vec3& up);
glm::dmat4 view_matrix(const Camera& c);
glm::dmat4 projection_matrix(const Camera& c, double aspect);
// The ray through pixel (x, y) of a width x height viewport (y down, pixel units).
Ray cursor_ray(const Camera& c, double x, double y, double width, double height);
// Pixel position (y down) of a world point; z is the NDC depth (outside [-1,1]: clipped).
Vec3 project_to_screen(const Camera& c, const Vec3& p, double width, double height);

// Mouse motion in pixels -> rotation; pitch stays within +-89 degrees.
void orbit(Camera& c, double dx_px, double dy_px);
// Moves target and eye so the point under the cursor follows it (viewport height in px).
void pan(Camera& c, double dx_px, double dy_px, double viewport_height);
// Zooms by `factor` (< 1 closer) toward `toward` (the surface point under the cursor, or a
// point on the cursor ray), keeping that point under the cursor.
void zoom_toward(Camera& c, double factor, const Vec3& toward);
// A scale bar for the view: a round length (1, 2 or 5 x 10^k mesh units) and its length in
// pixels at the depth of the target, at most max_px long (and more than 0.4 x max_px).
struct ScaleBar {
  double length = 0;  // mesh units
  double pixels = 0;
};
ScaleBar scale_bar(const Camera& c, double viewport_height_px, double max_px);

// Centres the box and sets the distance so it fills the view.
void frame_box(Camera& c, const BBox& box);

enum class StandardView { Front, Back, Left, Right, Top, Bottom };
void set_standard_view(Camera& c, StandardView v);

}  // namespace geotext::editor
