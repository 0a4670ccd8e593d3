// Intersections in words (see the header).
#include "core/patch/describe_intersections.h"

#include <map>

#include "core/base/format_number.h"

namespace geotext {

std::vector<GlyphCollision> describe_intersections(const Mesh& base, const MeshGeometry& geom,
                                                   const TextPatch& patch,
                                                   const std::vector<PatchIntersection>& pairs,
                                                   const MappedText* text) {
  const int nb = patch.base_vertex_count;
  auto pos = [&](int v) { return v < nb ? point(base, v) : patch.vertices[v - nb]; };
  auto glyph_of = [&](int f) {
    return f < static_cast<int>(patch.face_glyph.size()) ? patch.face_glyph[f] : -1;
  };
  // Each glyph's mean direction: its faces' area-weighted normals (tops and floors only).
  std::map<int, Vec3> facing;
  for (size_t f = 0; f < patch.faces.size(); ++f) {
    if (f < patch.face_kind.size() && patch.face_kind[f] != PatchFaceKind::Top) continue;
    const auto& t = patch.faces[f];
    facing[glyph_of(static_cast<int>(f))] += glm::cross(pos(t[1]) - pos(t[0]), pos(t[2]) - pos(t[0]));
  }
  std::map<std::pair<int, std::string>, int> count;
  for (const PatchIntersection& x : pairs) {
    const int g = glyph_of(x.patch_face);
    if (x.other_is_base) {
      const bool away = glm::dot(geom.frames[x.other].n, facing[g]) < 0;
      ++count[{g, away ? "the far side of a thin part" : "a nearby surface"}];
    } else if (x.other == x.patch_face) {
      ++count[{g, "a degenerate triangle"}];
    } else {
      const int h = glyph_of(x.other);
      if (g == h)
        ++count[{g, "itself"}];
      else if (g < 0 || h < 0)
        ++count[{std::max(g, h), "a nearby surface"}];
      else
        ++count[{std::min(g, h), "glyph " + glyph_label(text, std::max(g, h))}];
    }
  }
  std::vector<GlyphCollision> out;
  for (const auto& [k, n] : count) out.push_back({k.first, k.second, n});
  return out;
}

std::string intersection_message(const std::vector<GlyphCollision>& collisions,
                                 const MappedText* text, double offset,
                                 std::optional<double> max_valid_offset) {
  const std::string verb = offset > 0 ? "emboss" : offset < 0 ? "engrave" : "imprint";
  const std::string done = offset > 0 ? "embossed" : offset < 0 ? "engraved" : "imprinted";
  int total = 0;
  std::string where;
  int last = -2;
  for (const GlyphCollision& c : collisions) {
    total += c.pairs;
    if (c.glyph != last) {
      where += where.empty() ? "" : "; ";
      where += c.glyph < 0 ? std::string("the cut surface around the text meets ")
                           : glyph_label(text, c.glyph) + " meets ";
      last = c.glyph;
    } else {
      where += ", ";
    }
    where += c.with + " (" + std::to_string(c.pairs) + (c.pairs == 1 ? " pair)" : " pairs)");
  }
  std::string msg = "the " + done + " text is not a valid solid: " + where + " (" +
                    std::to_string(total) + " intersecting triangle pairs, exact check)";
  if (max_valid_offset) {
    if (*max_valid_offset != 0)
      msg += "; the largest " + verb + " offset valid there is " + format_number(*max_valid_offset) +
             " (found by bisection on the patch): use that offset or less, move the curve to a "
             "smoother or thicker part of the mesh, or make the text larger";
    else
      msg += "; no " + verb + " offset is valid there: move the curve to a smoother or thicker "
             "part of the mesh, or make the text larger";
  } else if (offset != 0) {
    msg += "; use a smaller offset, move the curve to a smoother or thicker part of the mesh, "
           "or make the text larger";
  } else {
    msg += "; move the curve";
  }
  return msg;
}

}  // namespace geotext
