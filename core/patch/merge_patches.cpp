#include "core/patch/merge_patches.h"

#include <algorithm>
#include <string>

#include "core/base/errors.h"
#include "core/base/index_map.h"

namespace geotext {

TextPatch merge_patches(const std::vector<const TextPatch*>& patches) {
  TextPatch out;
  if (patches.empty()) return out;
  out.base_vertex_count = patches[0]->base_vertex_count;
  out.text_only = patches[0]->text_only;
  // The shading fields are optional (a patch made by hand may lack them); the merge keeps
  // them only when every input has them, so they stay aligned with vertices and faces.
  bool normals = true, kinds = true, glyphs = true, flagged = false;
  for (const TextPatch* p : patches) {
    normals = normals && p->vertex_normals.size() == p->vertices.size();
    kinds = kinds && p->face_kind.size() == p->faces.size();
    glyphs = glyphs && p->face_glyph.size() == p->faces.size();
    flagged = flagged || !p->face_intersects.empty();
  }
  size_t vertices = 0, faces = 0, replaced = 0;
  for (const TextPatch* p : patches)
    vertices += p->vertices.size(), faces += p->faces.size(), replaced += p->replaced_faces.size();
  out.vertices.reserve(vertices);
  out.faces.reserve(faces);
  out.face_is_text.reserve(faces);
  if (normals) out.vertex_normals.reserve(vertices);
  if (kinds) out.face_kind.reserve(faces);
  if (glyphs) out.face_glyph.reserve(faces);
  out.replaced_faces.reserve(replaced);
  IndexMap owner(patches.size() > 1 ? replaced : 0);  // replaced base face -> patch index
  for (size_t i = 0; i < patches.size(); ++i) {
    const TextPatch& p = *patches[i];
    GEOTEXT_ASSERT(p.base_vertex_count == out.base_vertex_count,
                   "patches built on different base meshes");
    GEOTEXT_ASSERT(p.face_is_text.size() == p.faces.size(), "face_is_text size");
    int shared = 0;
    size_t other = 0;
    // A single patch's faces are its own: only a second one can overlap the first.
    if (patches.size() > 1)
      for (int f : p.replaced_faces) {
        auto [at, inserted] = owner.emplace(f, static_cast<int>(i));
        if (!inserted) ++shared, other = static_cast<size_t>(*at);
      }
    if (shared > 0)
      throw InputError("items[" + std::to_string(other) + "] and items[" + std::to_string(i) +
                       "] overlap: their text covers " + std::to_string(shared) +
                       " common faces of the mesh; move one item so the two do not touch");
    const int base = out.base_vertex_count;
    const int shift = static_cast<int>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), p.vertices.begin(), p.vertices.end());
    if (shift == 0) {  // the first patch's vertices keep their indices
      out.faces.insert(out.faces.end(), p.faces.begin(), p.faces.end());
    } else {
      for (const auto& f : p.faces) {
        std::array<int, 3> g = f;
        for (int& v : g)
          if (v >= base) v += shift;
        out.faces.push_back(g);
      }
    }
    out.face_is_text.insert(out.face_is_text.end(), p.face_is_text.begin(), p.face_is_text.end());
    if (normals)
      out.vertex_normals.insert(out.vertex_normals.end(), p.vertex_normals.begin(), p.vertex_normals.end());
    if (kinds) out.face_kind.insert(out.face_kind.end(), p.face_kind.begin(), p.face_kind.end());
    if (glyphs) out.face_glyph.insert(out.face_glyph.end(), p.face_glyph.begin(), p.face_glyph.end());
    if (flagged) {  // an unchecked or clean patch contributes zeros
      const size_t at = out.face_intersects.size();
      out.face_intersects.resize(at + p.faces.size(), 0);
      std::copy(p.face_intersects.begin(), p.face_intersects.end(), out.face_intersects.begin() + at);
    }
    out.replaced_faces.insert(out.replaced_faces.end(), p.replaced_faces.begin(),
                              p.replaced_faces.end());
    out.text_only = out.text_only && p.text_only;
  }
  if (!std::is_sorted(out.replaced_faces.begin(), out.replaced_faces.end()))
    std::sort(out.replaced_faces.begin(), out.replaced_faces.end());
  return out;
}

}  // namespace geotext
