// What one pipeline run did (docs/ARCHITECTURE.md, "The data"): milliseconds per stage
// in the GeoText paper's columns (Tables 3–6: outline mapping, curve generation, text
// generation, self-intersection, collision, total), counts, per-glyph shifts, curve point
// snap distances, warnings and the closed/manifold check of the output. The CLI writes it
// as JSON (`--report`, keys documented in docs/CLI.md "report JSON"); the editor shows it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/types.h"
#include "core/layout/layout_text.h"
#include "core/layout/mapped_text.h"
#include "core/layout/printability.h"
#include "core/patch/build_text.h"
#include "core/project/project.h"
#include "core/project/snap_curve_points.h"

namespace geotext {

struct StageTimes {
  // The paper's columns.
  double outline_mapping_ms = 0.0;     // mapping the glyph control points onto the surface
  double curve_generation_ms = 0.0;    // geodesic lines / Béziers of the outlines
  double text_generation_ms = 0.0;     // cutting the outlines in, labelling, building the solid
  double self_intersection_ms = 0.0;   // dynamic-mapping self-intersection search (paper §4.1)
  double collision_ms = 0.0;           // inter-glyph collision search (paper §4.2)
  double total_ms = 0.0;               // the whole pipeline call (load, check, export excluded)
  // Outside the paper's columns (included in total_ms unless noted).
  double snap_ms = 0.0;                // curve points onto the surface
  double placement_curve_ms = 0.0;     // the geodesic Hermite curve through the points
  double shaping_ms = 0.0;             // font loading (cached) and HarfBuzz shaping
  double apply_ms = 0.0;               // copying base + patch into the output mesh (O(mesh))
  double check_ms = 0.0;               // closed/manifold check of the output (not in total)
  double load_ms = 0.0;                // reading the mesh and building its caches (CLI; not in total)
  double export_ms = 0.0;              // writing the output files (CLI; not in total)
  // The base mesh's own self-intersection check (core/project/base_check.h): run once per
  // mesh on a thread of its own, beside loading and building. Not in total.
  double base_check_ms = 0.0;
  StageTimes& operator+=(const StageTimes& o);
};

struct ReportCounts {
  int glyphs = 0;             // glyphs laid out (blank ones included)
  int contours = 0;           // closed outlines on the surface
  int control_points = 0;     // mapped outline control points
  int outline_points = 0;     // surface points of all outlines
  int faces_cut = 0;          // base faces the outlines cross (retriangulated)
  int text_faces = 0;         // |T_F|: faces enclosed by the outlines (after cutting)
  int boundary_vertices = 0;  // |V_pair|: vertices on the outline, each paired with its copy
  int replaced_faces = 0;     // base faces the patch replaces (cut and enclosed)
  int patch_faces = 0;        // faces the patch brings
  int glyph_groups = 0;       // groups of glyphs built apart, on all cores (1 per item built
                              // together: docs/ARCHITECTURE.md, "Glyphs on both cores")
  int output_vertices = 0;    // of the output mesh (0 when it was not built)
  int output_faces = 0;
  ReportCounts& operator+=(const ReportCounts& o);
};

struct GlyphReport {
  std::string text;              // the cluster, UTF-8
  double start_s = 0.0;          // arc length of its origin after shifts, mesh units
  double shift = 0.0;            // arc length added by self-intersection / collision avoidance
  double self_intersection_shift = 0.0;  // ... of which to undo a self-intersection
  double collision_shift = 0.0;          // ... of which to clear an earlier glyph
  bool hit_boundary = false;     // a trace of this glyph reached a mesh boundary
  bool self_intersecting = false;  // a self-intersection remained
  bool colliding = false;        // a collision remained
};

struct CurvePointReport {
  Vec3 given{0.0};          // the position given (CLI X,Y,Z or project position)
  Vec3 position{0.0};       // where it landed on the surface
  int face = -1;            // ... in this face
  Vec3 bary{0.0};           // ... at these barycentrics (face_corners() order)
  double distance = 0.0;    // |given - position|, mesh units
  bool resnapped = false;   // stored face/bary were not used (absent or not fitting the mesh)
  std::string reason;       // why, when a stored face/bary was discarded
};

struct ItemReport {
  std::string text;
  std::string svg;                     // the logo file laid out instead of text ("" for text)
  std::string font_family, font_file;  // as resolved
  double size = 0.0;                   // em height actually used (fit: the fitted one)
  std::string mapping;                 // "static" | "dynamic"
  double offset = 0.0;
  bool text_only = false;
  double curve_length = 0.0;           // placement curve arc length, mesh units
  double text_area = 0.0;              // area of T_F on the base surface
  double volume_change = 0.0;          // output minus base volume (text-only: the solid's)
  int self_intersections = -1;         // intersecting triangle pairs in and around the patch
                                       // (exact check); -1 = unchecked
  bool valid_solid = false;            // checked and no intersecting pair, seamless, manifold
  std::optional<double> max_valid_offset;  // not valid: largest valid offset of the same sign
  std::string offset_field;            // direction field used (BuildReport::offset_field)
  std::vector<GlyphCollision> collisions;  // what intersects, per glyph
  std::string invalid_reason;          // not valid: what collides where, what to change
  bool patch_seamless = false;         // core/patch's local check: every patch edge matched
  bool patch_manifold = false;         // core/patch's local check: one fan per patch vertex
  StageTimes times;
  ReportCounts counts;
  std::vector<GlyphReport> glyphs;
  std::vector<CurvePointReport> curve_points;
  std::vector<PrintFinding> printability;  // strokes, gaps, height below the printer's minimum
  std::vector<std::string> warnings;
};

// The closed / manifold check of the output mesh.
struct OutputCheck {
  bool checked = false;            // false: the check was not run (fields below meaningless)
  bool closed = false;             // no boundary edges
  bool manifold = false;           // no non-manifold vertices or edges
  bool oriented = false;           // every interior edge is used once in each direction
  int boundary_edges = 0;
  int non_manifold_vertices = 0;
  int non_manifold_edges = 0;      // edges with more than two faces (including input ones)
  int components = 0;
  bool input_closed = false;       // the base mesh, for comparison: closed in -> closed out
  bool input_manifold = false;
};

struct Report {
  std::string mesh;                // the mesh file, when there is one
  int mesh_vertices = 0, mesh_faces = 0;
  double mesh_bbox_diagonal = 0.0;
  int mesh_self_intersection_pairs = -1;  // the base's own intersecting face pairs; -1 unchecked
  StageTimes times;                // summed over the items, plus load/apply/check/export
  ReportCounts counts;             // summed over the items, plus the output mesh
  std::vector<ItemReport> items;
  OutputCheck output;
  // Every item checked and valid, and no two items intersect each other.
  bool valid_solid = false;
  std::string invalid_reason;         // why not, naming the item and glyphs ("" when valid)
  std::vector<std::string> outputs;   // files written (CLI)
  std::vector<std::string> warnings;  // every item's warnings, prefixed with the item, and more
};

// The per-glyph and per-point parts, as every report writes them.
std::vector<GlyphReport> glyph_reports(const MappedText& text);
std::vector<CurvePointReport> curve_point_reports(const SnapCurveResult& snapped,
                                                  const std::vector<ProjectCurvePoint>& given);

// What `geotext layout --report` writes: the front half of one item without a build.
struct LayoutReport {
  LayoutTimings layout;            // core/layout's own times and counts
  double placement_curve_ms = 0.0, snap_ms = 0.0, shaping_ms = 0.0, load_ms = 0.0;
  int mesh_faces = 0;
  int curve_samples = 0;           // sampled points of the placement curve
  double size = 0.0;               // em height used, mesh units
  double curve_length = 0.0, text_length = 0.0;
  std::string mapping, font_family, font_file;
  std::vector<GlyphReport> glyphs;
  std::vector<CurvePointReport> curve_points;
  std::vector<std::string> missing;   // characters the font has no glyph for
  std::vector<std::string> warnings;
};

nlohmann::json to_json(const GlyphReport& g);
nlohmann::json to_json(const CurvePointReport& p);
nlohmann::json to_json(const LayoutReport& r);
nlohmann::json to_json(const StageTimes& t);
nlohmann::json to_json(const ReportCounts& c);
nlohmann::json to_json(const Report& report);

}  // namespace geotext
