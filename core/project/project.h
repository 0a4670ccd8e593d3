// The project document, version 1 (docs/CLI.md "project file"): a mesh and
// the text items placed on it. The editor saves it, `geotext build` rebuilds it headless.
// Loading checks every field and names the one that is wrong; keys this version does not
// know are kept, per object, and written back on save.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/length_unit.h"
#include "core/base/types.h"
#include "core/font/font.h"
#include "core/patch/build_text.h"
#include "core/layout/layout_text.h"

namespace geotext {

inline constexpr int kProjectVersion = 1;  // the newest version this build reads and writes


// One clicked curve point as stored: face/bary locate it on the mesh it was made on;
// `position` lets it survive a re-exported mesh (re-snapped when face/bary do not fit).
struct ProjectCurvePoint {
  int face = -1;             // -1: not given, snap from position
  Vec3 bary{1.0, 0.0, 0.0};  // barycentrics in face_corners() order
  Vec3 position{0.0};        // world position, mesh units
  nlohmann::json extra = nlohmann::json::object();  // the object as read, unknown keys kept
};

struct ProjectItem {
  std::string text;                             // UTF-8, non-empty unless `svg`; '\n' starts a line
  std::filesystem::path svg;                    // a logo: an SVG file laid out instead of the text
                                                // (absolute in memory, relative in the file)
  std::string font;                             // family[:style] or a font file; "" = default
  std::vector<FontVariation> variations;        // variable-font axis values; empty = the default instance
  double line_spacing = 1.0;                    // × the font's line height between lines (> 0)
  double size = 1.0;                            // em height, mesh units (> 0); ignored with fit
  bool fit = false;                             // size chosen so the text spans the curve
  Mapping mapping = Mapping::Static;           // paper §3.2.2 (core/layout)
  double offset = 0.1;                          // signed: > 0 emboss, < 0 engrave, 0 imprint
  bool text_only = false;                       // a separate watertight text solid
  double spacing = 0.0;                         // extra letter spacing, em units
  double start = 0.0;                           // arc length where the text starts, mesh units
  Align align = Align::Start;                  // where the text sits on the curve
  int samples = 4;                              // samples per outline segment (>= 1)
  bool closed = false;                          // the curve is a closed loop
  OffsetNormals normal_mode = OffsetNormals::Smooth;  // "smooth" | "vertex" | "average" (core/patch)
  std::vector<ProjectCurvePoint> curve;         // the clicked points, in order
  nlohmann::json extra = nlohmann::json::object();  // the object as read, unknown keys kept
};

struct Project {
  int version = kProjectVersion;
  std::filesystem::path mesh;  // absolute in memory; written relative to the project file
  std::vector<ProjectItem> items;
  LengthUnit unit = LengthUnit::Millimeter;  // what a mesh unit is ("unit"; absent: mm)
  nlohmann::json extra = nlohmann::json::object();  // the top-level object as read
};

// Reads and checks a project file. Throws IoError for a missing/unreadable file or bad
// JSON, and InputError naming the field for a wrong value ("items[0].size must be a
// positive number") or a version newer than kProjectVersion. `mesh` comes back absolute.
Project load_project(const std::filesystem::path& path);
// Parses a project from JSON text; relative mesh paths resolve against `base_dir`.
// `what` names the source in messages (usually the file name).
Project parse_project(const nlohmann::json& doc, const std::filesystem::path& base_dir,
                      const std::string& what);

// Writes the project atomically (temp file + rename; on failure nothing is left and the
// old file is untouched). The mesh path is written relative to the project file's folder.
void save_project(const std::filesystem::path& path, const Project& project);
// The JSON that save_project writes: extra keys first, then the known keys over them.
nlohmann::json project_to_json(const Project& project, const std::filesystem::path& base_dir);

// Axis values as JSON, {"wght": 700, "wdth": 80}: the project file's `variations` and the
// form every `--json` output gives them in.
nlohmann::json variations_json(const std::vector<FontVariation>& variations);

const char* to_string(OffsetNormals m);  // "smooth" | "vertex" | "average"
// "smooth" | "vertex" | "average"; InputError otherwise.
OffsetNormals parse_offset_normals(const std::string& text);

}  // namespace geotext
