// `geotext layout`: text laid out on the surface along a curve, without cutting it in: the
// mapped outlines go to --outlines OUT.json, per-stage timings and counts to --report
// R.json. Both files are written atomically.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/base/errors.h"
#include "core/export/save_file_atomic.h"
#include "core/project/item_stages.h"
#include "core/project/outlines_json.h"
#include "core/project/pipeline.h"
#include "core/project/report.h"
#include "core/base/timing.h"
#include "editor/cli/verb.h"

namespace geotext::cli {
namespace {

using nlohmann::json;

// An output path must name a file in an existing folder; checked before any work.
void check_output(const std::string& option, const std::filesystem::path& p) {
  const auto dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir))
    throw IoError(option + " '" + p.string() + "': folder '" + dir.string() + "' does not exist");
  if (std::filesystem::is_directory(p)) throw IoError(option + " '" + p.string() + "' is a folder");
}

int run_layout(Args& args) {
  const std::string mesh_path = args.required("--mesh");
  ProjectItem item;
  read_text_or_logo(args, "layout", item);
  const std::string curve_text = args.required("--curve");
  const std::string font_spec = args.value("--font").value_or("");
  std::vector<FontVariation> variations;
  if (auto v = args.value("--variation")) variations = parse_font_variations(*v);
  const std::optional<double> size = args.number("--size");
  const bool fit = args.flag("--fit");
  const std::string mapping = args.value("--mapping").value_or("static");
  const double start = args.number("--start", 0.0);
  const std::string align = args.value("--align").value_or("start");
  const double spacing = args.number("--spacing", 0.0);
  const double line_spacing = args.number("--line-spacing", 1.0);
  const int samples = args.integer("--samples", LayoutOptions{}.samples);
  const bool closed = args.flag("--closed");
  const std::string outlines_path = args.required("--outlines");
  const std::optional<std::string> report_path = args.value("--report");
  args.finish();

  if (size && fit) throw InputError("give either --size or --fit, not both");
  item.font = font_spec;
  item.variations = variations;
  item.fit = fit || !size;
  if (size) item.size = *size;
  item.mapping = parse_mapping(mapping);
  item.align = parse_align(align);
  item.start = start;
  item.spacing = spacing;
  item.line_spacing = line_spacing;
  item.samples = samples;
  item.closed = closed;
  if (item.svg.empty() && item.text.empty()) throw InputError("--text is empty");
  check_output("--outlines", outlines_path);
  if (report_path) {
    check_output("--report", *report_path);
    if (std::filesystem::absolute(*report_path) == std::filesystem::absolute(outlines_path))
      throw IoError("--report and --outlines name the same file '" + outlines_path + "'");
  }
  const std::vector<ProjectCurvePoint> given = parse_curve_points(curve_text, "--curve");
  if (given.size() < 2)
    throw InputError("--curve needs at least 2 points \"X,Y,Z;X,Y,Z\", got " + std::to_string(given.size()));
  item.curve = given;

  const auto pm = load_pipeline_mesh(mesh_path, /*start_base_check=*/false);
  const MeshGeometry& geom = pm->geometry;

  FrontOptions front_opt;
  front_opt.snap.point_name = [](size_t i) { return "--curve point " + std::to_string(i + 1); };
  front_opt.shape.allow_missing = true;  // missing glyphs are listed, not fatal
  FontCache fonts;
  const auto front = update_item_front(*pm, item, fonts, front_opt);
  if (front->failure) std::rethrow_exception(front->failure);
  GEOTEXT_ASSERT(front->complete(), "the layout verb's front half ran every stage");
  const Font font = fonts.get(font_spec, variations);
  const ItemCurve& ic = *front->curve;
  const SnapCurveResult& snapped = ic.snapped;
  const double shape_ms = front->shape_ms;
  const LayoutTimings& tm = front->layout_timings;
  const MappedText& mt = *front->text;
  const PlacementCurve& curve = ic.curve;
  std::vector<std::string> warnings = ic.warnings();
  warnings.insert(warnings.end(), mt.warnings.begin(), mt.warnings.end());

  json outlines = outlines_to_json(geom, mt);
  outlines["text"] = item.text;
  outlines["svg"] = item.svg.empty() ? json(nullptr) : json(item.svg.string());
  outlines["font"] = {{"family", font.family()}, {"style", font.style()}, {"file", font.file()}};
  if (!item.variations.empty()) outlines["font"]["variations"] = variations_json(font.variations());
  outlines["mapping"] = to_string(item.mapping);
  outlines["start_s"] = mt.start_s;
  outlines["text_length"] = mt.text_length;
  outlines["missing"] = mt.missing;
  for (size_t k = 0; k < mt.glyphs.size(); ++k) {
    const MappedGlyph& g = mt.glyphs[k];
    json& jg = outlines["glyphs"][k];
    jg["self_intersection_shift"] = g.self_intersection_shift;
    jg["collision_shift"] = g.collision_shift;
    jg["self_intersecting"] = g.self_intersecting;
    jg["colliding"] = g.colliding;
    jg["control_points"] = static_cast<int>(g.control_points.size());
  }
  save_file_atomic(outlines_path, outlines.dump(1) + "\n");

  if (report_path) {
    LayoutReport rep;
    rep.layout = tm;
    rep.placement_curve_ms = ic.curve_ms;
    rep.snap_ms = ic.snap_ms;
    rep.shaping_ms = shape_ms;
    rep.load_ms = pm->load_ms;
    rep.mesh_faces = geom.num_faces;
    rep.curve_samples = static_cast<int>(curve.path.points.size());
    rep.size = mt.scale;
    rep.curve_length = mt.curve_length;
    rep.text_length = mt.text_length;
    rep.mapping = to_string(item.mapping);
    rep.font_family = font.family();
    rep.font_file = font.file();
    rep.glyphs = glyph_reports(mt);
    rep.curve_points = curve_point_reports(snapped, given);
    rep.missing = mt.missing;
    rep.warnings = warnings;
    save_file_atomic(*report_path, to_json(rep).dump(2) + "\n");
  }

  std::printf("laid out %d glyphs (%d contours, %d surface points) at size %.6g along a curve of length %.6g "
              "in %.3f ms; wrote %s\n",
              tm.glyphs, tm.contours, tm.outline_points, mt.scale, mt.curve_length, tm.total_ms,
              outlines_path.c_str());
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  return 0;
}

}  // namespace

GEOTEXT_VERB("layout", "lay text out on the surface along a curve and write the outlines",
             "usage: geotext layout --mesh M (--text T | --svg LOGO.svg) --curve \"X,Y,Z;X,Y,Z;...\" [--font F]\n"
             "         [--size H | --fit] [--mapping static|dynamic] [--start S]\n"
             "         [--align start|center|end] [--spacing K] [--line-spacing F] [--samples N] [--closed]\n"
             "         --outlines OUT.json [--report R.json]\n"
             "\n"
             "Maps the glyph outlines of T onto the mesh along the placement curve through the points\n"
             "(snapped to the surface) and writes them, without cutting them into the mesh.\n"
             "\n"
             "  --mesh M          mesh file (OBJ, PLY, STL, OFF, glTF, GLB)\n"
             "  --text T          the text (UTF-8; right-to-left scripts are shaped right to left)\n"
             "  --svg LOGO.svg    a logo instead of text: its filled shapes as one glyph, --size high\n"
             "                    (docs/CLI.md, \"Logos\")\n"
             "  --curve P         curve points \"X,Y,Z;X,Y,Z;...\" (at least 2)\n"
             "  --font F          family[:style] or a .ttf/.otf file (default Liberation Sans)\n"
             "  --variation V     variable-font axes, e.g. wght=700,wdth=80\n"
             "  --size H          em height in mesh units\n"
             "  --fit             choose the size so the text spans the curve from --start to its end\n"
             "                    (the default when --size is not given)\n"
             "  --mapping M       static (one frame per glyph, default) or dynamic (each point follows\n"
             "                    the curve)\n"
             "  --start S         arc-length offset from the aligned end, mesh units (default 0)\n"
             "  --align A         start, center or end along the curve, in reading order (default start)\n"
             "  --spacing K       extra space between glyphs, em units (default 0)\n"
             "  --line-spacing F  lines of a text with newlines, F line heights apart (default 1)\n"
             "  --samples N       geodesic Bezier samples per outline curve segment (default 4)\n"
             "  --closed          the curve is a loop\n"
             "  --outlines OUT    write the mapped outlines as JSON (keys in docs/CLI.md, \"layout\")\n"
             "  --report R        write per-stage milliseconds, counts, shifts and warnings as JSON\n"
             "\n"
             "Text longer than the curve is an error that says how much curve is missing. Glyph shifts\n"
             "(self-intersection, collisions), boundary hits and missing glyphs are warnings on stderr\n"
             "and fields in both files.",
             &run_layout);

}  // namespace geotext::cli
