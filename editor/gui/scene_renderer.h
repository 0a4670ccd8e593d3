// Draws the scene: the base mesh minus the faces the text patch replaces, the patch (text
// faces in their own colour, faces of the exact check's intersecting pairs in red:
// editor/app/patch_draw_order.h), a wireframe overlay, and the overlay lines and points
// (curve, outlines, boxes, control points). Uploading a new patch costs the patch's size:
// the base stays on the GPU and is drawn as the index ranges between replaced faces.
#pragma once

#include <epoxy/gl.h>

#include <vector>

#include <glm/glm.hpp>

#include "core/patch/text_patch.h"
#include "core/geodesic/crease_normals.h"
#include "core/geodesic/mesh_geometry.h"
#include "editor/app/camera.h"
#include "editor/gui/gl_program.h"

namespace geotext::gui {

struct RenderSettings {
  bool flat = false;         // face normals instead of smooth vertex normals
  // Edges bending more than this shade sharp (core/geodesic/crease_normals.h): flat CAD
  // faces look flat, smooth scans stay smooth. 180: every edge smooth.
  float crease_degrees = 40.0f;
  bool wireframe = false;    // edges over the shaded surface
  bool show_result = true;   // the built patch (off: the plain base mesh)
  glm::vec4 background{0.17f, 0.18f, 0.2f, 1.0f};
  glm::vec4 base_color{0.72f, 0.74f, 0.78f, 1.0f};
  glm::vec4 text_color{0.95f, 0.52f, 0.12f, 1.0f};
  glm::vec4 intersect_color{0.9f, 0.06f, 0.06f, 1.0f};  // faces where the solid intersects
  // The two-light headlight (shaders/mesh.frag): the key light comes from the view direction
  // plus this world-space offset (above and to the right of the eye); both lights in light_color.
  glm::vec3 key_offset{0.3f, 0.5f, 0.2f};
  glm::vec3 light_color{1.0f, 1.0f, 1.0f};
};

// Overlay geometry for one frame, in world coordinates.
struct Overlay {
  struct Vertex {
    glm::vec3 p;
    glm::vec4 c;
  };
  std::vector<Vertex> lines;   // pairs
  std::vector<Vertex> small_points, large_points;
  void clear() { lines.clear(); small_points.clear(); large_points.clear(); }
  void line(const Vec3& a, const Vec3& b, glm::vec4 c) {
    lines.push_back({glm::vec3(a), c});
    lines.push_back({glm::vec3(b), c});
  }
  void polyline(const std::vector<Vec3>& pts, bool closed, glm::vec4 c) {
    for (size_t i = 0; i + 1 < pts.size(); ++i) line(pts[i], pts[i + 1], c);
    if (closed && pts.size() > 2) line(pts.back(), pts.front(), c);
  }
};

class SceneRenderer {
 public:
  SceneRenderer();  // needs a current GL 3.3 context; throws on shader errors
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // O(mesh): once per mesh load, and when the crease angle changes (then set the patch again).
  void set_mesh(const MeshGeometry& geom, double crease_degrees);
  // The same with the crease normals made already (crease_normals(geom, ...)).
  void set_mesh(const MeshGeometry& geom, CreaseNormals crease);
  double crease_degrees() const { return crease_.crease_degrees; }
  void set_patch(const TextPatch& patch, const MeshGeometry& geom);  // O(patch)
  void clear_patch();
  // Base faces drawn in the warning colour over the base: the base's own intersecting faces
  // (core/project/base_check.h). Cleared by set_mesh.
  void set_flagged_faces(const std::vector<int>& faces, const MeshGeometry& geom);
  // Draws into the currently bound framebuffer of width x height pixels.
  void draw(const editor::Camera& cam, int width, int height, const RenderSettings& s,
            const Overlay& overlay);

 private:
  void draw_base(bool with_patch);
  GlProgram mesh_prog_, line_prog_;
  GLuint base_vao_ = 0, base_vbo_ = 0, base_ibo_ = 0;
  GLsizei base_faces_ = 0;
  GLuint patch_vao_ = 0, patch_vbo_ = 0;
  // Intersecting faces first, then the other text faces, then the rest (patch_draw_order).
  GLsizei patch_red_verts_ = 0, patch_text_verts_ = 0, patch_base_verts_ = 0;
  bool patch_text_only_ = false, have_patch_ = false;
  std::vector<GLsizei> range_counts_;    // base index ranges between replaced faces
  std::vector<const void*> range_offsets_;
  GLuint flagged_vao_ = 0, flagged_vbo_ = 0;
  GLsizei flagged_verts_ = 0;
  GLuint overlay_vao_ = 0, overlay_vbo_ = 0;
  glm::vec3 eye_{0.0f};
  CreaseNormals crease_;  // of the base: its split vertices, and the patch's normals near creases
};

}  // namespace geotext::gui
