#include "core/project/project.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/base/errors.h"
#include "core/export/save_file_atomic.h"

namespace geotext {
namespace {

using nlohmann::json;

// Reads fields of one JSON object, each message naming the field by its full path
// ("items[0].size"). Missing optional fields keep the default already in the output.
class FieldReader {
 public:
  FieldReader(const json& obj, std::string where, const std::string& source)
      : obj_(obj), where_(std::move(where)), source_(source) {
    if (!obj_.is_object()) fail(where_.empty() ? "the document" : where_, "must be a JSON object");
  }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(source_ + ": " + field + " " + what);
  }
  std::string name(const char* key) const { return where_.empty() ? key : where_ + "." + key; }
  const json* find(const char* key) const {
    auto it = obj_.find(key);
    return it == obj_.end() ? nullptr : &*it;
  }
  const json& require(const char* key) const {
    const json* v = find(key);
    if (!v) fail(name(key), "is missing");
    return *v;
  }

  void number(const char* key, double& out, bool positive = false) const {
    const json* v = find(key);
    if (!v) return;
    if (!v->is_number() || !std::isfinite(v->get<double>()) ||
        (positive && !(v->get<double>() > 0.0)))
      fail(name(key), positive ? "must be a positive number" : "must be a finite number");
    out = v->get<double>();
  }
  void integer(const char* key, int& out, int min_value) const {
    const json* v = find(key);
    if (!v) return;
    if (!v->is_number_integer() || v->get<long long>() < min_value ||
        v->get<long long>() > 1000000000LL)
      fail(name(key), "must be an integer >= " + std::to_string(min_value));
    out = v->get<int>();
  }
  void boolean(const char* key, bool& out) const {
    const json* v = find(key);
    if (!v) return;
    if (!v->is_boolean()) fail(name(key), "must be true or false");
    out = v->get<bool>();
  }
  void string(const char* key, std::string& out) const {
    const json* v = find(key);
    if (!v) return;
    if (!v->is_string()) fail(name(key), "must be a string");
    out = v->get<std::string>();
  }
  template <class E, size_t N>
  void choice(const char* key, E& out, const std::pair<const char*, E> (&options)[N]) const {
    const json* v = find(key);
    if (!v) return;
    std::string list;
    for (size_t i = 0; i < N; ++i) {
      if (v->is_string() && v->get<std::string>() == options[i].first) {
        out = options[i].second;
        return;
      }
      list += (i ? (i + 1 == N ? " or \"" : ", \"") : "\"") + std::string(options[i].first) + "\"";
    }
    fail(name(key), "must be " + list);
  }
  Vec3 vec3(const char* key, const char* what) const {
    const json& v = require(key);
    if (!v.is_array() || v.size() != 3) fail(name(key), std::string("must be ") + what);
    Vec3 out;
    for (int k = 0; k < 3; ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<double>()))
        fail(name(key), std::string("must be ") + what);
      out[k] = v[k].get<double>();
    }
    return out;
  }

 private:
  const json& obj_;
  std::string where_;
  const std::string& source_;
};

constexpr std::pair<const char*, Mapping> kMappings[] = {{"static", Mapping::Static},
                                                             {"dynamic", Mapping::Dynamic}};
constexpr std::pair<const char*, Align> kAligns[] = {
    {"start", Align::Start}, {"center", Align::Center}, {"end", Align::End}};
constexpr std::pair<const char*, OffsetNormals> kNormalModes[] = {
    {"vertex", OffsetNormals::Vertex},
    {"average", OffsetNormals::GlyphAverage},
    {"smooth", OffsetNormals::Smooth}};

ProjectCurvePoint parse_curve_point(const json& obj, const std::string& where,
                                    const std::string& source) {
  FieldReader r(obj, where, source);
  ProjectCurvePoint p;
  p.extra = obj;
  p.position = r.vec3("position", "[x, y, z] with finite numbers");
  // face/bary are optional: without them the point is snapped from its position.
  if (r.find("face") || r.find("bary")) {
    r.require("face");
    r.integer("face", p.face, 0);
    p.bary = r.vec3("bary", "three finite barycentric coordinates");
  }
  return p;
}

// "variations": {"wght": 700, "wdth": 80}; the axes the font has are checked when it loads.
std::vector<FontVariation> parse_variations(const FieldReader& r) {
  std::vector<FontVariation> out;
  const json* v = r.find("variations");
  if (!v) return out;
  if (!v->is_object())
    r.fail(r.name("variations"), "must be an object of axis tags and values, e.g. {\"wght\": 700}");
  for (const auto& [tag, value] : v->items()) {
    if (tag.size() != 4)
      r.fail(r.name("variations"), "has axis '" + tag + "': axis tags are four characters (\"wght\", \"wdth\")");
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      r.fail(r.name("variations") + "." + tag, "must be a finite number");
    out.push_back({tag, value.get<double>()});
  }
  return out;
}

ProjectItem parse_item(const json& obj, const std::string& where, const std::string& source,
                       const std::filesystem::path& base_dir) {
  FieldReader r(obj, where, source);
  ProjectItem item;
  item.extra = obj;
  std::string svg;
  r.string("svg", svg);
  if (!svg.empty()) {
    std::filesystem::path p = svg;
    item.svg = (p.is_absolute() ? p : base_dir / p).lexically_normal();
  }
  if (item.svg.empty()) r.require("text");
  r.string("text", item.text);
  if (item.text.empty() && item.svg.empty())
    r.fail(r.name("text"), "must not be empty (or give \"svg\", a logo file)");
  r.string("font", item.font);
  item.variations = parse_variations(r);
  r.number("line_spacing", item.line_spacing, /*positive=*/true);
  r.number("size", item.size, /*positive=*/true);
  r.boolean("fit", item.fit);
  r.choice("mapping", item.mapping, kMappings);
  r.number("offset", item.offset);
  r.boolean("text_only", item.text_only);
  r.number("spacing", item.spacing);
  r.number("start", item.start);
  r.choice("align", item.align, kAligns);
  r.integer("samples", item.samples, 1);
  r.boolean("closed", item.closed);
  r.choice("normal_mode", item.normal_mode, kNormalModes);
  const json& curve = r.require("curve");
  if (!curve.is_array()) r.fail(r.name("curve"), "must be an array of points");
  for (size_t i = 0; i < curve.size(); ++i)
    item.curve.push_back(
        parse_curve_point(curve[i], r.name("curve") + "[" + std::to_string(i) + "]", source));
  return item;
}

json vec3_json(const Vec3& v) { return json::array({v.x, v.y, v.z}); }

}  // namespace

json variations_json(const std::vector<FontVariation>& variations) {
  json v = json::object();
  for (const FontVariation& a : variations) v[a.axis] = a.value;
  return v;
}

const char* to_string(OffsetNormals m) {
  for (const auto& [name, mode] : kNormalModes)
    if (mode == m) return name;
  return "smooth";
}

OffsetNormals parse_offset_normals(const std::string& text) {
  for (const auto& [name, mode] : kNormalModes)
    if (text == name) return mode;
  throw InputError("normal mode must be 'smooth', 'vertex' or 'average', got '" + text + "'");
}

Project parse_project(const json& doc, const std::filesystem::path& base_dir,
                      const std::string& what) {
  FieldReader r(doc, "", what);
  Project project;
  project.extra = doc;
  const json& version = r.require("version");
  if (!version.is_number_integer() || version.get<long long>() < 1)
    r.fail("version", "must be a positive integer");
  if (version.get<long long>() > kProjectVersion)
    throw InputError(what + ": project version " + std::to_string(version.get<long long>()) +
                     " is newer than this geotext reads (version " +
                     std::to_string(kProjectVersion) + "); update geotext to open it");
  project.version = version.get<int>();
  const json& mesh = r.require("mesh");
  if (!mesh.is_string() || mesh.get<std::string>().empty())
    r.fail("mesh", "must be a non-empty path (relative to the project file)");
  std::filesystem::path mesh_path = mesh.get<std::string>();
  project.mesh = (mesh_path.is_absolute() ? mesh_path : base_dir / mesh_path).lexically_normal();
  if (doc.contains("unit")) {
    const json& unit = doc["unit"];
    if (!unit.is_string()) r.fail("unit", "must be a length unit: mm, cm, m, in, ft or um");
    try {
      project.unit = parse_length_unit(unit.get<std::string>());
    } catch (const InputError&) {
      r.fail("unit", "must be a length unit: mm, cm, m, in, ft or um (got '" + unit.get<std::string>() + "')");
    }
  }
  const json& items = r.require("items");
  if (!items.is_array()) r.fail("items", "must be an array");
  for (size_t i = 0; i < items.size(); ++i)
    project.items.push_back(
        parse_item(items[i], "items[" + std::to_string(i) + "]", what, base_dir));
  return project;
}

Project load_project(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError("cannot read project '" + path.string() + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read project '" + path.string() + "': no such file or not readable");
  std::stringstream ss;
  ss << in.rdbuf();
  json doc = json::parse(ss.str(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded())
    throw IoError("project '" + path.string() + "' is not valid JSON");
  auto base = std::filesystem::absolute(path, ec).parent_path();
  return parse_project(doc, base, path.string());
}

json project_to_json(const Project& project, const std::filesystem::path& base_dir) {
  json doc = project.extra.is_object() ? project.extra : json::object();
  doc["version"] = kProjectVersion;
  // Relative to the project file so the pair can move together; proximate falls back to
  // the absolute path where no relative one exists.
  doc["mesh"] = std::filesystem::proximate(project.mesh, base_dir).generic_string();
  doc["unit"] = unit_symbol(project.unit);
  json items = json::array();
  for (const auto& item : project.items) {
    json o = item.extra.is_object() ? item.extra : json::object();
    o["text"] = item.text;
    if (item.svg.empty())
      o.erase("svg");
    else
      o["svg"] = std::filesystem::proximate(item.svg, base_dir).generic_string();
    o["font"] = item.font;
    if (item.variations.empty())
      o.erase("variations");
    else
      o["variations"] = variations_json(item.variations);
    o["line_spacing"] = item.line_spacing;
    o["size"] = item.size;
    o["fit"] = item.fit;
    o["mapping"] = to_string(item.mapping);
    o["offset"] = item.offset;
    o["text_only"] = item.text_only;
    o["spacing"] = item.spacing;
    o["start"] = item.start;
    o["align"] = to_string(item.align);
    o["samples"] = item.samples;
    o["closed"] = item.closed;
    o["normal_mode"] = to_string(item.normal_mode);
    json curve = json::array();
    for (const auto& p : item.curve) {
      json c = p.extra.is_object() ? p.extra : json::object();
      if (p.face >= 0) {
        c["face"] = p.face;
        c["bary"] = vec3_json(p.bary);
      } else {
        c.erase("face");
        c.erase("bary");
      }
      c["position"] = vec3_json(p.position);
      curve.push_back(std::move(c));
    }
    o["curve"] = std::move(curve);
    items.push_back(std::move(o));
  }
  doc["items"] = std::move(items);
  return doc;
}

void save_project(const std::filesystem::path& path, const Project& project) {
  std::error_code ec;
  auto base = std::filesystem::absolute(path, ec).parent_path();
  save_file_atomic(path, project_to_json(project, base).dump(2) + "\n");
}

}  // namespace geotext
