#include "editor/gui/scene_renderer.h"

#include <cstdint>

#include "editor/app/patch_draw_order.h"

namespace geotext::gui {
namespace {

struct MeshVertex {
  glm::vec3 p, n;
};

void mesh_attribs() {
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(sizeof(glm::vec3)));
}

}  // namespace

SceneRenderer::SceneRenderer()
    : mesh_prog_("mesh.vert", "mesh.frag"), line_prog_("line.vert", "line.frag") {
  glGenVertexArrays(1, &base_vao_);
  glGenBuffers(1, &base_vbo_);
  glGenBuffers(1, &base_ibo_);
  glGenVertexArrays(1, &patch_vao_);
  glGenBuffers(1, &patch_vbo_);
  glGenVertexArrays(1, &flagged_vao_);
  glGenBuffers(1, &flagged_vbo_);
  glGenVertexArrays(1, &overlay_vao_);
  glGenBuffers(1, &overlay_vbo_);
  glBindVertexArray(overlay_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Overlay::Vertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Overlay::Vertex),
                        reinterpret_cast<const void*>(sizeof(glm::vec3)));
  glBindVertexArray(0);
}

SceneRenderer::~SceneRenderer() {
  GLuint vaos[] = {base_vao_, patch_vao_, flagged_vao_, overlay_vao_};
  GLuint bufs[] = {base_vbo_, base_ibo_, patch_vbo_, flagged_vbo_, overlay_vbo_};
  glDeleteVertexArrays(4, vaos);
  glDeleteBuffers(5, bufs);
}

void SceneRenderer::set_mesh(const MeshGeometry& geom, double crease_degrees) {
  set_mesh(geom, crease_normals(geom, crease_degrees));
}

void SceneRenderer::set_mesh(const MeshGeometry& geom, CreaseNormals crease) {
  // One GPU vertex per crease class (a vertex on a sharp edge is one per side), indexed per
  // face in face order, so the replaced faces are still index ranges.
  crease_ = std::move(crease);
  std::vector<MeshVertex> verts(crease_.class_vertex.size());
  for (size_t k = 0; k < verts.size(); ++k)
    verts[k] = {glm::vec3(geom.positions[crease_.class_vertex[k]]), glm::vec3(crease_.class_normal[k])};
  std::vector<uint32_t> idx(crease_.corner_class.begin(), crease_.corner_class.end());
  glBindVertexArray(base_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, base_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(MeshVertex)),
               verts.data(), GL_STATIC_DRAW);
  mesh_attribs();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, base_ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(uint32_t)),
               idx.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  base_faces_ = static_cast<GLsizei>(geom.corners.size());
  flagged_verts_ = 0;
  clear_patch();
}

void SceneRenderer::set_flagged_faces(const std::vector<int>& faces, const MeshGeometry& geom) {
  // Flat shaded: a face that intersects another is seldom smooth with its neighbours.
  std::vector<MeshVertex> verts;
  verts.reserve(3 * faces.size());
  for (int f : faces) {
    const auto& c = geom.corners[f];
    const Vec3 n = glm::cross(geom.positions[c[1]] - geom.positions[c[0]],
                              geom.positions[c[2]] - geom.positions[c[0]]);
    const double len = glm::length(n);
    const glm::vec3 unit = len > 0 ? glm::vec3(n / len) : glm::vec3(0, 0, 1);
    for (int k = 0; k < 3; ++k) verts.push_back({glm::vec3(geom.positions[c[k]]), unit});
  }
  glBindVertexArray(flagged_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, flagged_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(MeshVertex)),
               verts.data(), GL_STATIC_DRAW);
  mesh_attribs();
  glBindVertexArray(0);
  flagged_verts_ = static_cast<GLsizei>(verts.size());
}

void SceneRenderer::clear_patch() {
  have_patch_ = false;
  patch_red_verts_ = patch_text_verts_ = patch_base_verts_ = 0;
  range_counts_.clear();
  range_offsets_.clear();
}

void SceneRenderer::set_patch(const TextPatch& patch, const MeshGeometry& geom) {
  auto pos = [&](int v) {
    return v < patch.base_vertex_count ? geom.positions[v]
                                       : patch.vertices[v - patch.base_vertex_count];
  };
  // Unindexed triangles grouped by colour (intersecting, text, surface), so the colours are
  // three draw calls. The normals (core/patch/text_patch.h) make the surface around the
  // text and the text tops shade smoothly, exactly like the base, with a crease at the
  // walls, which carry their face normal.
  const std::vector<Vec3> normals =
      patch_corner_normals(patch, geom.positions, geom.vertex_normals, &crease_);
  const editor::PatchDrawOrder order = editor::patch_draw_order(patch);
  std::vector<MeshVertex> verts;
  verts.reserve(patch.faces.size() * 3);
  for (int f : order.faces)
    for (int k = 0; k < 3; ++k)
      verts.push_back({glm::vec3(pos(patch.faces[f][k])), glm::vec3(normals[3 * f + k])});
  patch_red_verts_ = 3 * order.count[static_cast<size_t>(editor::PatchColor::Intersecting)];
  patch_text_verts_ = 3 * order.count[static_cast<size_t>(editor::PatchColor::Text)];
  patch_base_verts_ = 3 * order.count[static_cast<size_t>(editor::PatchColor::Surface)];
  glBindVertexArray(patch_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, patch_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(MeshVertex)),
               verts.data(), GL_DYNAMIC_DRAW);
  mesh_attribs();
  glBindVertexArray(0);

  // The base without the replaced faces: the index ranges between them.
  range_counts_.clear();
  range_offsets_.clear();
  patch_text_only_ = patch.text_only;
  int next = 0;
  auto add_range = [&](int from, int to) {
    if (to > from) {
      range_counts_.push_back(3 * (to - from));
      range_offsets_.push_back(
          reinterpret_cast<const void*>(static_cast<uintptr_t>(from) * 3 * sizeof(uint32_t)));
    }
  };
  if (!patch.text_only)
    for (int f : patch.replaced_faces) {
      add_range(next, f);
      next = f + 1;
    }
  add_range(next, base_faces_);
  have_patch_ = true;
}

void SceneRenderer::draw_base(bool with_patch) {
  glBindVertexArray(base_vao_);
  if (with_patch && have_patch_ && !patch_text_only_) {
    if (!range_counts_.empty())
      glMultiDrawElements(GL_TRIANGLES, range_counts_.data(), GL_UNSIGNED_INT,
                          range_offsets_.data(), static_cast<GLsizei>(range_counts_.size()));
  } else {
    glDrawElements(GL_TRIANGLES, base_faces_ * 3, GL_UNSIGNED_INT, nullptr);
  }
}

void SceneRenderer::draw(const editor::Camera& cam, int width, int height,
                         const RenderSettings& s, const Overlay& overlay) {
  glViewport(0, 0, width, height);
  glClearColor(s.background.r, s.background.g, s.background.b, s.background.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glm::mat4 vp(editor::projection_matrix(cam, double(width) / std::max(height, 1)) *
               editor::view_matrix(cam));
  mesh_prog_.use();
  mesh_prog_.set("u_view_proj", vp);
  mesh_prog_.set("u_eye", glm::vec3(editor::camera_eye(cam)));
  mesh_prog_.set("u_wire", 0.0f);
  mesh_prog_.set("u_key_offset", s.key_offset);
  mesh_prog_.set("u_light", s.light_color);
  // Faces are pushed back in depth so lines on the surface win the depth test.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  const bool patch_on = s.show_result && have_patch_;
  if (base_faces_ > 0) {
    mesh_prog_.set("u_flat", s.flat ? 1 : 0);
    mesh_prog_.set("u_color", s.base_color);
    draw_base(patch_on);
    if (flagged_verts_) {  // at the base's own depth: GL_LEQUAL lets the later draw win
      mesh_prog_.set("u_color", s.intersect_color);
      glBindVertexArray(flagged_vao_);
      glDrawArrays(GL_TRIANGLES, 0, flagged_verts_);
    }
  }
  if (patch_on) {
    mesh_prog_.set("u_flat", s.flat ? 1 : 0);  // walls carry face normals, so smooth is right
    glBindVertexArray(patch_vao_);
    mesh_prog_.set("u_color", s.intersect_color);
    if (patch_red_verts_) glDrawArrays(GL_TRIANGLES, 0, patch_red_verts_);
    mesh_prog_.set("u_color", s.text_color);
    if (patch_text_verts_) glDrawArrays(GL_TRIANGLES, patch_red_verts_, patch_text_verts_);
    mesh_prog_.set("u_color", s.base_color);
    if (patch_base_verts_)
      glDrawArrays(GL_TRIANGLES, patch_red_verts_ + patch_text_verts_, patch_base_verts_);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  if (s.wireframe && base_faces_ > 0) {
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    mesh_prog_.set("u_wire", 1.0f);
    mesh_prog_.set("u_color", glm::vec4(0.1f, 0.1f, 0.12f, 1.0f));
    draw_base(patch_on);
    if (patch_on) {
      glBindVertexArray(patch_vao_);
      glDrawArrays(GL_TRIANGLES, 0, patch_red_verts_ + patch_text_verts_ + patch_base_verts_);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  // Overlay: lines, then points, each a small depth bias toward the eye.
  glEnable(GL_PROGRAM_POINT_SIZE);
  line_prog_.use();
  line_prog_.set("u_view_proj", vp);
  line_prog_.set("u_depth_bias", 2e-4f);
  glBindVertexArray(overlay_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo_);
  auto draw_batch = [&](const std::vector<Overlay::Vertex>& v, GLenum mode, float size) {
    if (v.empty()) return;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Overlay::Vertex)),
                 v.data(), GL_STREAM_DRAW);
    line_prog_.set("u_point_size", size);
    line_prog_.set("u_round", mode == GL_POINTS ? 1 : 0);
    glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
  };
  glLineWidth(1.0f);
  draw_batch(overlay.lines, GL_LINES, 1.0f);
  draw_batch(overlay.small_points, GL_POINTS, 5.0f);
  line_prog_.set("u_depth_bias", 1e-3f);
  draw_batch(overlay.large_points, GL_POINTS, 11.0f);
  glBindVertexArray(0);
}

}  // namespace geotext::gui
