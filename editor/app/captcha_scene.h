// One random CAPTCHA scene (`geotext captcha`, docs/CLI.md): where a word goes on a model,
// how it is built, the view it is seen from and the colours. GL-free plain data and free
// functions; editor/gui/render_captcha.h only draws what these choose.
// A scene is drawn before the pipeline runs, from the surface alone (a geodesic through a
// random surface point, across the view), and checked again after it, on the glyphs the
// pipeline laid out (check_captcha_view).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/layout/mapped_text.h"
#include "core/project/pipeline.h"
#include "core/project/project.h"
#include "editor/app/camera.h"
#include "editor/app/captcha_random.h"

namespace geotext::editor {

// What makes a view readable. The world's up is +Y, as in the editor's camera.
struct CaptchaLimits {
  double max_view_angle_deg = 45.0;  // between the direction to the eye and the surface
                                     // normal (region_normal over a quarter of the em
                                     // size), at every point of every glyph's box
  double max_tilt_deg = 25.0;        // view direction from the region's normal (drawn below it)
  double max_pitch_deg = 60.0;       // camera above / below the horizon: regions facing
                                     // further up or down are not front-facing
  double max_roll_deg = 10.0;        // text direction turned on the surface from screen horizontal
  double min_width = 0.4;            // text width on screen, fraction of the image width
  double max_width = 0.6;
  double margin = 0.05;              // kept clear of text at every image edge, fraction of that side
  double min_size = 0.045;           // em height, fraction of the mesh's bounding-box diagonal
  double max_size = 0.065;
};

// Colours (RGB, 0..1) and the key light, as editor/gui/scene_renderer.h's RenderSettings.
struct CaptchaLook {
  glm::dvec3 background{0.0};
  glm::dvec3 base_color{0.0};
  glm::dvec3 text_color{0.0};
  glm::dvec3 light_color{1.0};  // multiplies both lights (tinted white)
  Vec3 key_offset{0.3, 0.5, 0.2};  // the key light comes from (view direction + key_offset)
};

struct CaptchaScene {
  ProjectItem item;  // text, font, size, mapping, offset, centred on a 3-point curve
  Camera camera;     // perspective, Y up
  double width_fraction = 0.6;  // wanted text width on screen (fit_captcha_camera)
  CaptchaLook look;
};

// Faces by cumulative area, so a random surface point is uniform over the area.
struct CaptchaSurface {
  std::vector<double> cumulative_area;  // per face: area of faces 0..f
  double diagonal = 1.0;                // of the bounding box
};
CaptchaSurface make_captcha_surface(const MeshGeometry& geom);

// Draws a scene for `word` (shaped width `width_em` in em units, font spec `font`) on a
// width x height image: a random surface point and a view within the limits of its normal;
// the text runs across the view along a geodesic through the point. nullopt when the draw
// is unusable (faces too far up or down, the curve leaves the mesh, the region bends away
// from the view or is hidden by another part), with the reason in *why.
std::optional<CaptchaScene> draw_captcha_scene(const PipelineMesh& mesh,
                                               const CaptchaSurface& surface, CaptchaRng& rng,
                                               const std::string& word, const std::string& font,
                                               double width_em, const CaptchaLimits& limits,
                                               int width, int height, std::string* why);

// Random colours and light: a dark or light background, a muted base colour and a text
// colour of a clearly different hue and saturation, so the word reads on every model.
CaptchaLook draw_captcha_look(CaptchaRng& rng);

// What check_captcha_view found.
struct CaptchaViewCheck {
  bool ok = false;
  std::string reason;            // why not, when !ok
  double max_view_angle_deg = 0; // the largest angle met between eye direction and normal
};

// Centres the camera on the laid-out text and sets its distance so the text spans
// scene.width_fraction of the image width.
void fit_captcha_camera(CaptchaScene& scene, const MappedText& text, int width, int height);
// The built text against the limits: every glyph box corner and origin in frame (margins),
// facing the eye within max_view_angle_deg, not hidden by the mesh; glyphs left to right
// on screen and upright; no glyph that hit a boundary, stopped, collided or lost an outline.
CaptchaViewCheck check_captcha_view(const PipelineMesh& mesh, const CaptchaScene& scene,
                                    const MappedText& text, const CaptchaLimits& limits,
                                    int width, int height);

// Interpolated vertex normal of a surface point (unit).
Vec3 smooth_normal(const MeshGeometry& geom, const SurfacePoint& p);
// The surface's normal at the scale of a letter, which is what decides how obliquely a
// reader sees it: the area-weighted mean of the face normals within `radius` of p (a cube)
// that face the same side as p's own normal, so a scan's small bumps do not count and the
// far side of a thin part does not cancel it. Unit; p's smooth normal when none is found.
Vec3 region_normal(const PipelineMesh& mesh, const SurfacePoint& p, double radius);

}  // namespace geotext::editor
