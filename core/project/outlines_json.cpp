#include "core/project/outlines_json.h"

namespace geotext {
namespace {

using nlohmann::json;

json vec3_json(const Vec3& v) { return json::array({v.x, v.y, v.z}); }

json point_json(const MeshGeometry& geom, const SurfacePoint& p) {
  return {{"xyz", vec3_json(position(geom, p))}, {"face", p.face}, {"bary", vec3_json(p.bary)}};
}

}  // namespace

json outlines_to_json(const MeshGeometry& geom, const MappedText& text) {
  json glyphs = json::array();
  for (const MappedGlyph& g : text.glyphs) {
    json contours = json::array();
    for (const MappedContour& c : g.contours) {
      json points = json::array();
      for (const SurfacePoint& p : c.path.points) points.push_back(point_json(geom, p));
      contours.push_back({{"winding", c.winding}, {"points", std::move(points)}});
    }
    json box = json::array();
    for (const Vec3& corner : g.box) box.push_back(vec3_json(corner));
    glyphs.push_back({{"text", g.text},
                      {"origin", point_json(geom, g.origin)},
                      {"frame", {{"T", vec3_json(g.T)}, {"N", vec3_json(g.N)}, {"n", vec3_json(g.n)}}},
                      {"line", g.line},
                      {"start", g.start_s},
                      {"shift", g.shift},
                      {"box", std::move(box)},
                      {"hit_boundary", g.hit_boundary},
                      {"contours", std::move(contours)}});
  }
  return {{"scale", text.scale},
          {"curve_length", text.curve_length},
          {"glyphs", std::move(glyphs)},
          {"warnings", text.warnings}};
}

json outlines_to_json(const MeshGeometry& geom, const std::vector<const MappedText*>& items) {
  json out = json::array();
  for (const MappedText* t : items) out.push_back(outlines_to_json(geom, *t));
  return {{"items", std::move(out)}};
}

}  // namespace geotext
