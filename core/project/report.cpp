#include "core/project/report.h"

namespace geotext {
namespace {

using nlohmann::json;

json vec3_json(const Vec3& v) { return json::array({v.x, v.y, v.z}); }

}  // namespace

StageTimes& StageTimes::operator+=(const StageTimes& o) {
  outline_mapping_ms += o.outline_mapping_ms;
  curve_generation_ms += o.curve_generation_ms;
  text_generation_ms += o.text_generation_ms;
  self_intersection_ms += o.self_intersection_ms;
  collision_ms += o.collision_ms;
  total_ms += o.total_ms;
  snap_ms += o.snap_ms;
  placement_curve_ms += o.placement_curve_ms;
  shaping_ms += o.shaping_ms;
  apply_ms += o.apply_ms;
  check_ms += o.check_ms;
  load_ms += o.load_ms;
  export_ms += o.export_ms;
  base_check_ms += o.base_check_ms;
  return *this;
}

ReportCounts& ReportCounts::operator+=(const ReportCounts& o) {
  glyphs += o.glyphs;
  contours += o.contours;
  control_points += o.control_points;
  outline_points += o.outline_points;
  faces_cut += o.faces_cut;
  text_faces += o.text_faces;
  boundary_vertices += o.boundary_vertices;
  replaced_faces += o.replaced_faces;
  patch_faces += o.patch_faces;
  glyph_groups += o.glyph_groups;
  output_vertices += o.output_vertices;
  output_faces += o.output_faces;
  return *this;
}

std::vector<GlyphReport> glyph_reports(const MappedText& text) {
  std::vector<GlyphReport> out;
  for (const MappedGlyph& g : text.glyphs)
    out.push_back({g.text, g.start_s, g.shift, g.self_intersection_shift, g.collision_shift,
                   g.hit_boundary, g.self_intersecting, g.colliding});
  return out;
}

std::vector<CurvePointReport> curve_point_reports(const SnapCurveResult& snapped,
                                                  const std::vector<ProjectCurvePoint>& given) {
  std::vector<CurvePointReport> out;
  for (size_t i = 0; i < snapped.points.size(); ++i) {
    const SnappedPoint& s = snapped.points[i];
    out.push_back({given[i].position, s.position, s.point.face, s.point.bary, s.distance,
                   s.resnapped, s.reason});
  }
  return out;
}

json to_json(const GlyphReport& g) {
  return {{"text", g.text},
          {"start", g.start_s},
          {"shift", g.shift},
          {"self_intersection_shift", g.self_intersection_shift},
          {"collision_shift", g.collision_shift},
          {"hit_boundary", g.hit_boundary},
          {"self_intersecting", g.self_intersecting},
          {"colliding", g.colliding}};
}

json to_json(const CurvePointReport& p) {
  return {{"given", vec3_json(p.given)},
          {"xyz", vec3_json(p.position)},
          {"face", p.face},
          {"bary", vec3_json(p.bary)},
          {"distance", p.distance},
          {"resnapped", p.resnapped},
          {"reason", p.reason}};
}

json to_json(const LayoutReport& r) {
  const LayoutTimings& t = r.layout;
  json glyphs = json::array(), points = json::array();
  for (const GlyphReport& g : r.glyphs) glyphs.push_back(to_json(g));
  for (const CurvePointReport& p : r.curve_points) points.push_back(to_json(p));
  return {{"times_ms", {{"outline_mapping", t.mapping_ms},
                        {"curve_generation", t.curves_ms},
                        {"self_intersection", t.self_intersection_ms},
                        {"collision", t.collision_ms},
                        {"layout_total", t.total_ms},
                        {"placement_curve", r.placement_curve_ms},
                        {"snap", r.snap_ms},
                        {"shaping", r.shaping_ms},
                        {"load", r.load_ms}}},
          {"counts", {{"glyphs", t.glyphs},
                      {"contours", t.contours},
                      {"control_points", t.control_points},
                      {"outline_points", t.outline_points},
                      {"traces", t.traces},
                      {"self_intersections", t.self_intersections},
                      {"collisions", t.collisions},
                      {"shifted_glyphs", t.shifted_glyphs},
                      {"mesh_faces", r.mesh_faces},
                      {"curve_samples", r.curve_samples}}},
          {"size", r.size},
          {"curve_length", r.curve_length},
          {"text_length", r.text_length},
          {"mapping", r.mapping},
          {"font", {{"family", r.font_family}, {"file", r.font_file}}},
          {"curve_points", std::move(points)},
          {"glyphs", std::move(glyphs)},
          {"missing", r.missing},
          {"warnings", r.warnings}};
}

json to_json(const StageTimes& t) {
  return {{"outline_mapping", t.outline_mapping_ms},
          {"curve_generation", t.curve_generation_ms},
          {"text_generation", t.text_generation_ms},
          {"self_intersection", t.self_intersection_ms},
          {"collision", t.collision_ms},
          {"total", t.total_ms},
          {"snap", t.snap_ms},
          {"placement_curve", t.placement_curve_ms},
          {"shaping", t.shaping_ms},
          {"apply", t.apply_ms},
          {"check", t.check_ms},
          {"load", t.load_ms},
          {"export", t.export_ms},
          {"base_check", t.base_check_ms}};
}

json to_json(const ReportCounts& c) {
  return {{"glyphs", c.glyphs},
          {"contours", c.contours},
          {"control_points", c.control_points},
          {"outline_points", c.outline_points},
          {"faces_cut", c.faces_cut},
          {"text_faces", c.text_faces},
          {"boundary_vertices", c.boundary_vertices},
          {"replaced_faces", c.replaced_faces},
          {"patch_faces", c.patch_faces},
          {"glyph_groups", c.glyph_groups},
          {"output_vertices", c.output_vertices},
          {"output_faces", c.output_faces}};
}

json to_json(const Report& r) {
  json items = json::array();
  for (const ItemReport& it : r.items) {
    json glyphs = json::array(), points = json::array();
    for (const GlyphReport& g : it.glyphs) glyphs.push_back(to_json(g));
    for (const CurvePointReport& p : it.curve_points) points.push_back(to_json(p));
    json collisions = json::array();
    for (const GlyphCollision& c : it.collisions)
      collisions.push_back({{"glyph", c.glyph},
                            {"text", c.glyph >= 0 && c.glyph < static_cast<int>(it.glyphs.size())
                                         ? it.glyphs[c.glyph].text
                                         : std::string()},
                            {"with", c.with},
                            {"pairs", c.pairs}});
    json printability = json::array();
    for (const PrintFinding& f : it.printability)
      printability.push_back({{"kind", f.kind},
                              {"glyph", f.glyph >= 0 ? json(f.glyph) : json(nullptr)},
                              {"other_glyph", f.other >= 0 ? json(f.other) : json(nullptr)},
                              {"width", f.width},
                              {"where", {f.where.x, f.where.y, f.where.z}},
                              {"message", f.message}});
    items.push_back({{"text", it.text},
                     {"svg", it.svg.empty() ? json(nullptr) : json(it.svg)},
                     {"font", {{"family", it.font_family}, {"file", it.font_file}}},
                     {"size", it.size},
                     {"mapping", it.mapping},
                     {"offset", it.offset},
                     {"text_only", it.text_only},
                     {"curve_length", it.curve_length},
                     {"text_area", it.text_area},
                     {"volume_change", it.volume_change},
                     {"self_intersections", it.self_intersections},
                     {"self_intersection_pairs", it.self_intersections},
                     {"valid_solid", it.valid_solid},
                     {"max_valid_offset", it.max_valid_offset ? json(*it.max_valid_offset) : json(nullptr)},
                     {"offset_field", it.offset_field},
                     {"collisions", std::move(collisions)},
                     {"invalid_reason", it.invalid_reason},
                     {"patch_seamless", it.patch_seamless},
                     {"patch_manifold", it.patch_manifold},
                     {"times_ms", to_json(it.times)},
                     {"counts", to_json(it.counts)},
                     {"glyphs", std::move(glyphs)},
                     {"curve_points", std::move(points)},
                     {"printability", std::move(printability)},
                     {"warnings", it.warnings}});
  }
  const OutputCheck& o = r.output;
  json output = {{"checked", o.checked}};
  if (o.checked) {
    output["closed"] = o.closed;
    output["manifold"] = o.manifold;
    output["oriented"] = o.oriented;
    output["boundary_edges"] = o.boundary_edges;
    output["non_manifold_vertices"] = o.non_manifold_vertices;
    output["non_manifold_edges"] = o.non_manifold_edges;
    output["components"] = o.components;
    output["input_closed"] = o.input_closed;
    output["input_manifold"] = o.input_manifold;
  }
  return {{"geotext_report", 1},
          {"mesh", {{"file", r.mesh},
                    {"vertices", r.mesh_vertices},
                    {"faces", r.mesh_faces},
                    {"bbox_diagonal", r.mesh_bbox_diagonal},
                    {"self_intersection_pairs", r.mesh_self_intersection_pairs < 0
                                                    ? json(nullptr)
                                                    : json(r.mesh_self_intersection_pairs)}}},
          {"times_ms", to_json(r.times)},
          {"counts", to_json(r.counts)},
          {"items", std::move(items)},
          {"output", std::move(output)},
          {"valid_solid", r.valid_solid},
          {"invalid_reason", r.invalid_reason},
          {"outputs", r.outputs},
          {"warnings", r.warnings}};
}

}  // namespace geotext
