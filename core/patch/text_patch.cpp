// Shading normals of a text patch (see the header).
#include "core/patch/text_patch.h"

#include <cmath>

namespace geotext {

std::vector<Vec3> patch_corner_normals(const TextPatch& patch, const std::vector<Vec3>& base_positions,
                                       const std::vector<Vec3>& base_normals,
                                       const CreaseNormals* crease) {
  const double min_dot =
      !crease || crease->crease_degrees >= 180 ? -2.0 : std::cos(crease->crease_degrees * M_PI / 180.0);
  const int nb = patch.base_vertex_count;
  const bool have_normals = patch.vertex_normals.size() == patch.vertices.size();
  const bool have_kinds = patch.face_kind.size() == patch.faces.size();
  auto pos = [&](int v) { return v < nb ? base_positions[v] : patch.vertices[v - nb]; };
  std::vector<Vec3> out;
  out.reserve(patch.faces.size() * 3);
  for (size_t f = 0; f < patch.faces.size(); ++f) {
    const auto& c = patch.faces[f];
    Vec3 n = glm::cross(pos(c[1]) - pos(c[0]), pos(c[2]) - pos(c[0]));
    double len = glm::length(n);
    n = len > 0 ? n / len : Vec3(0, 0, 1);
    bool is_text = f < patch.face_is_text.size() && patch.face_is_text[f];
    // Without kinds a text face may be a wall, so all text shades flat (the old look).
    bool flat = have_kinds ? patch.face_kind[f] == PatchFaceKind::Wall : is_text;
    for (int v : c) {
      Vec3 s = n;
      if (!flat) {
        if (v < nb && crease && static_cast<size_t>(v) + 1 < crease->vertex_first.size()) {
          double best = -3;
          for (int i = crease->vertex_first[v]; i < crease->vertex_first[v + 1]; ++i) {
            const Vec3& m = crease->class_normal[crease->class_of_vertex[i]];
            if (glm::dot(m, n) > best) best = glm::dot(m, n), s = m;
          }
        } else if (v < nb && static_cast<size_t>(v) < base_normals.size()) {
          s = base_normals[v];
        } else if (v >= nb && have_normals) {
          s = patch.vertex_normals[v - nb];
        }
        if (glm::dot(s, n) < min_dot) s = n;
      }
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace geotext
