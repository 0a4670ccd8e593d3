// Variable fonts (OpenType font variations): the axes and named instances a font defines,
// read from HarfBuzz's fvar API, and one set of axis values applied to both libraries, so
// that FreeType's outlines and HarfBuzz's advances and kerning follow the same instance.
#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/base/errors.h"
#include "core/base/format_number.h"
#include "core/font/font_impl.h"
#include FT_MULTIPLE_MASTERS_H
#include <hb-ot.h>

namespace geotext {
namespace {

std::string tag_string(hb_tag_t tag) {
  char s[5] = {};
  hb_tag_to_string(tag, s);
  return s;
}

std::string name_of(hb_face_t* face, hb_ot_name_id_t id) {
  if (id == HB_OT_NAME_ID_INVALID) return "";
  unsigned length = hb_ot_name_get_utf8(face, id, HB_LANGUAGE_INVALID, nullptr, nullptr);
  std::string out(length + 1, '\0');
  unsigned size = length + 1;
  hb_ot_name_get_utf8(face, id, HB_LANGUAGE_INVALID, &size, out.data());
  out.resize(size);
  return out;
}

std::string axis_list(const FontImpl& f) {
  std::string list;
  for (const FontAxis& a : f.axes)
    list += (list.empty() ? "" : ", ") + a.tag + " " + format_number(a.min) + ".." + format_number(a.max);
  return list;
}

}  // namespace

void read_variation_axes(FontImpl& f) {
  hb_face_t* face = hb_font_get_face(f.hb_font);
  const unsigned count = hb_ot_var_get_axis_count(face);
  std::vector<hb_ot_var_axis_info_t> infos(count);
  unsigned n = count;
  if (count) hb_ot_var_get_axis_infos(face, 0, &n, infos.data());
  infos.resize(n);
  f.axes.clear();
  f.variations.clear();
  for (const auto& info : infos) {
    f.axes.push_back({tag_string(info.tag), name_of(face, info.name_id), info.min_value,
                      info.default_value, info.max_value,
                      (info.flags & HB_OT_VAR_AXIS_FLAG_HIDDEN) != 0});
    f.variations.push_back({f.axes.back().tag, info.default_value});
  }
  f.named_instances.clear();
  const unsigned instances = hb_ot_var_get_named_instance_count(face);
  for (unsigned i = 0; i < instances; ++i) {
    std::vector<float> coords(f.axes.size());
    unsigned length = unsigned(coords.size());
    hb_ot_var_named_instance_get_design_coords(face, i, &length, coords.data());
    FontNamedInstance instance;
    instance.name = name_of(face, hb_ot_var_named_instance_get_subfamily_name_id(face, i));
    for (size_t k = 0; k < f.axes.size(); ++k)
      instance.coordinates.push_back({f.axes[k].tag, k < length ? coords[k] : f.axes[k].default_value});
    f.named_instances.push_back(std::move(instance));
  }
}

void apply_variations(FontImpl& f, const std::vector<FontVariation>& values) {
  for (const FontVariation& v : values) {
    auto it = std::find_if(f.axes.begin(), f.axes.end(), [&](auto& a) { return a.tag == v.axis; });
    if (it == f.axes.end())
      throw FontError(f.axes.empty()
                          ? "font '" + f.family + "' (" + f.file + ") is not a variable font: it has no axis '" +
                                v.axis + "' (use a variable font such as Inter, or no variations)"
                          : "font '" + f.family + "' has no axis '" + v.axis + "'; its axes: " + axis_list(f));
    if (!(v.value >= it->min && v.value <= it->max))
      throw FontError("font '" + f.family + "': " + v.axis + " " + format_number(v.value) +
                      " is outside the axis's range " + format_number(it->min) + ".." +
                      format_number(it->max));
    f.variations[size_t(it - f.axes.begin())].value = v.value;
  }
  std::vector<FT_Fixed> design;
  std::vector<float> coords;
  for (const FontVariation& v : f.variations) {
    design.push_back(FT_Fixed(std::lround(v.value * 65536.0)));
    coords.push_back(float(v.value));
  }
  if (FT_Error err = FT_Set_Var_Design_Coordinates(f.face, FT_UInt(design.size()), design.data()))
    throw FontError("font file '" + f.file + "': FreeType cannot set its axes (error " +
                    std::to_string(err) + ")");
  hb_font_set_var_coords_design(f.hb_font, coords.data(), unsigned(coords.size()));
  f.outlines.clear();
}

std::vector<FontVariation> parse_font_variations(const std::string& text) {
  auto bad = [&](const std::string& why) -> InputError {
    return InputError("font variations '" + text + "': " + why +
                      " (expected AXIS=VALUE[,AXIS=VALUE...], e.g. wght=700,wdth=80)");
  };
  std::vector<FontVariation> out;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t comma = std::min(text.find(',', pos), text.size());
    const std::string part = text.substr(pos, comma - pos);
    const size_t eq = part.find('=');
    if (eq == std::string::npos) throw bad("'" + part + "' has no '='");
    const std::string tag = part.substr(0, eq), number = part.substr(eq + 1);
    if (tag.size() != 4) throw bad("axis tag '" + tag + "' is not four characters");
    double value = 0.0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (number.empty() || ec != std::errc() || end != number.data() + number.size() ||
        !std::isfinite(value))
      throw bad("'" + number + "' is not a number");
    for (const FontVariation& v : out)
      if (v.axis == tag) throw bad("axis '" + tag + "' is given twice");
    out.push_back({tag, value});
    pos = comma + 1;
  }
  return out;
}

std::string format_font_variations(const std::vector<FontVariation>& variations) {
  std::string out;
  for (const FontVariation& v : variations) {
    char buf[32];
    const auto end = std::to_chars(buf, buf + sizeof buf, v.value).ptr;  // shortest round trip
    out += (out.empty() ? "" : ",") + v.axis + "=" + std::string(buf, end);
  }
  return out;
}

}  // namespace geotext
