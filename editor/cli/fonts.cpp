// `geotext fonts [--json]`: the font families fontconfig knows and GeoText can load.
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/base/errors.h"
#include "core/font/font.h"
#include "core/project/project.h"
#include "editor/cli/verb.h"

namespace geotext::cli {
namespace {

// The design space of one variable face: its axes and named instances.
nlohmann::json variable_face_json(const std::string& file, int index) {
  nlohmann::json v{{"file", file}, {"index", index}};
  try {
    const Font font = load_font_file(file, index);
    v["axes"] = nlohmann::json::array();
    for (const FontAxis& a : font.axes())
      v["axes"].push_back({{"tag", a.tag}, {"name", a.name}, {"min", a.min},
                           {"default", a.default_value}, {"max", a.max}, {"hidden", a.hidden}});
    v["named_instances"] = nlohmann::json::array();
    for (const FontNamedInstance& n : font.named_instances())
      v["named_instances"].push_back({{"name", n.name}, {"coordinates", variations_json(n.coordinates)}});
  } catch (const FontError& e) {
    v["error"] = e.what();
  }
  return v;
}

std::string axes_text(const std::string& file, int index) {
  try {
    std::string out;
    const Font font = load_font_file(file, index);
    for (const FontAxis& a : font.axes())
      if (!a.hidden) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s %g..%g", a.tag.c_str(), a.min, a.max);
        out += (out.empty() ? "" : ", ") + std::string(buf);
      }
    return out;
  } catch (const FontError& e) {
    return e.what();
  }
}

int run_fonts(Args& args) {
  const bool json = args.flag("--json");
  args.finish();
  const std::vector<FontFamily> families = list_font_families();
  // The default spec resolves through the same fallback the pipeline uses.
  std::string default_family;
  try {
    default_family = load_font("").family();
  } catch (const FontError&) {
    default_family.clear();
  }
  if (json) {
    nlohmann::json out;
    out["default"] = default_family.empty() ? nlohmann::json(nullptr) : nlohmann::json(default_family);
    out["families"] = nlohmann::json::array();
    for (const FontFamily& f : families) {
      nlohmann::json fam{{"family", f.family}, {"styles", nlohmann::json::array()}, {"faces", nlohmann::json::array()}};
      for (size_t i = 0; i < f.styles.size(); ++i) {
        if (std::find(fam["styles"].begin(), fam["styles"].end(), f.styles[i]) == fam["styles"].end())
          fam["styles"].push_back(f.styles[i]);
        fam["faces"].push_back({{"style", f.styles[i]}, {"file", f.files[i]}, {"index", f.face_indices[i]},
                                {"instance", f.named_instances[i]}});
      }
      if (!f.variable_files.empty()) {
        fam["variable"] = nlohmann::json::array();
        for (size_t i = 0; i < f.variable_files.size(); ++i)
          fam["variable"].push_back(variable_face_json(f.variable_files[i], f.variable_face_indices[i]));
      }
      out["families"].push_back(std::move(fam));
    }
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  for (const FontFamily& f : families) {
    std::string styles;
    for (size_t i = 0; i < f.styles.size(); ++i)
      if (i == 0 || f.styles[i] != f.styles[i - 1]) styles += (styles.empty() ? "" : ", ") + f.styles[i];
    if (!f.variable_files.empty())
      styles += "; variable: " + axes_text(f.variable_files.front(), f.variable_face_indices.front());
    std::printf("%s%s: %s\n", f.family.c_str(), f.family == default_family ? " (default)" : "", styles.c_str());
  }
  std::printf("%zu families. Use one with --font \"Family\" or \"Family:style\" (e.g. \"Liberation Sans:bold\").\n",
              families.size());
  return 0;
}

}  // namespace

GEOTEXT_VERB("fonts", "list the installed font families (fontconfig)",
             "usage: geotext fonts [--json]\n"
             "\n"
             "Lists every font family fontconfig knows that GeoText can load (TrueType and\n"
             "OpenType/CFF faces), with its styles. Any listed family works as --font:\n"
             "  --font \"Liberation Sans\"        the regular face\n"
             "  --font \"Liberation Sans:bold\"   a style (bold, italic, style=Bold Italic, ...)\n"
             "  --font path/to/font.ttf         a file; collections take a face index: x.ttc:1\n"
             "The default font is Liberation Sans, falling back to DejaVu Sans.\n"
             "A variable font lists its axes: set them with --variation wght=700,wdth=80.\n"
             "\n"
             "options:\n"
             "  --json   print {\"default\": family, \"families\": [{\"family\", \"styles\",\n"
             "           \"faces\": [{\"style\", \"file\", \"index\", \"instance\"}],\n"
             "           \"variable\": [{\"file\", \"index\", \"axes\", \"named_instances\"}]}]}\n"
             "           (see docs/CLI.md)",
             &run_fonts);

}  // namespace geotext::cli
