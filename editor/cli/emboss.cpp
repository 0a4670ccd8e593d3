// `geotext emboss` (docs/CLI.md "emboss"): text along a curve of clicked points, built
// headless. The one-call pipeline does the work (core/project/pipeline.h); this file reads
// options into a ProjectItem and writes the outputs all or nothing
// (core/project/write_outputs.h).
#include <cstdio>

#include "core/base/errors.h"
#include "core/project/pipeline.h"
#include "core/project/write_outputs.h"
#include "editor/cli/print_checks.h"
#include "editor/cli/verb.h"

namespace geotext::cli {
namespace {

const char* kHelp = R"(geotext emboss --mesh M (--text T | --svg LOGO.svg) --curve "X,Y,Z;X,Y,Z;..." [options]

Writes text onto the mesh along a smooth geodesic curve through the given points and
builds it as a solid: embossed (offset > 0), engraved (offset < 0), imprinted (offset 0:
the outline is only cut into the mesh), or as a separate text solid (--text-only).
Every point snaps to the closest surface point; a point farther than 5 % of the mesh's
bounding-box diagonal is an error.

  --mesh M                the mesh (OBJ, PLY, STL, OFF, glTF, GLB)
  --text T                the text, UTF-8
  --svg LOGO.svg          a logo instead of text: the SVG's filled shapes (fill-rule
                          and transforms honoured; strokes, colours and <text> ignored)
                          as one glyph, --size its height
  --curve "X,Y,Z;..."     two or more points on the surface, in order
  --font F                family[:style] ("Liberation Sans:bold") or a font file
                          (default Liberation Sans, else DejaVu Sans)
  --variation V           variable-font axis values, e.g. wght=700,wdth=80 (the
                          axes of each font: `geotext fonts`)
  --size H                em height in mesh units (default 1)
  --fit                   choose the size so the text spans the curve (needs --offset)
  --mapping static|dynamic  one frame per glyph, or each point from its own curve
                          position (paper §3.2.2; default static)
  --offset D              signed height: > 0 emboss, < 0 engrave, 0 imprint
                          (default: a tenth of --size)
  --text-only             write the text solid alone (watertight; offset must not be 0)
  --start S               arc length where the text starts (default 0)
  --align start|center|end  where on the curve the text sits (default start)
  --spacing K             extra letter spacing, em units (default 0)
  --line-spacing F        lines of a text with newlines (--text $'one\ntwo'), F font
                          line heights apart, each below the one before (default 1)
  --samples N             samples per outline curve segment (default 4)
  --normal-mode smooth|vertex|average  the offset direction field: normals smoothed
                          at the scale of the offset (default; never folds on noisy
                          scans, falls back to a wider radius, then to average),
                          per-vertex normals, or one average normal per glyph (the paper)
  --allow-intersections   write the result even when the exact check finds that it
                          intersects itself or the mesh, or that the mesh itself
                          self-intersects (with a warning)
  --closed                the curve is a closed loop (3 or more points)
  --out OUT               the result: .glb/.gltf (base and text as separate primitives
                          and materials), .3mf (base and text as separate parts, for
                          slicers: docs/CLI.md, "3MF"), .obj, .ply, .stl, .off
  --unit U                what one mesh unit is: mm (default), cm, m, in, ft, um; the
                          3MF's unit, kept in --save-project
  --min-feature W         report strokes and gaps narrower than W on the surface (mesh
                          units; a printer's smallest feature, e.g. 0.4 for 0.4 mm)
  --min-height H          report an embossing lower than H (mesh units)
  --strict                exit 1 on any printability finding (without --min-feature /
                          --min-height: 0.4 mm each, in --unit)
  --outlines OUT.json     the mapped outlines per glyph (see docs/CLI.md)
  --report R.json         timings per stage, counts, shifts, warnings, output check
  --save-project P.json   a project file that `geotext build` rebuilds

Every result is checked exactly for self-intersections (the text against itself, other
glyphs and the mesh near it); an invalid one is refused with a message naming the glyph,
what it meets and the largest valid offset, and no file is written.
All outputs are written only when everything succeeded; on an error none is left.
Exit code 0 on success, 1 on bad input with one message on stderr.)";

int run_emboss(Args& args) {
  const std::string mesh_path = args.required("--mesh");
  ProjectItem item;
  read_text_or_logo(args, "emboss", item);
  const std::string curve_text = args.required("--curve");
  item.font = args.value("--font").value_or("");
  if (auto v = args.value("--variation")) item.variations = parse_font_variations(*v);
  auto size = args.number("--size");
  item.fit = args.flag("--fit");
  if (size && item.fit) throw InputError("emboss: give either --size or --fit, not both");
  item.size = size.value_or(1.0);
  if (!(item.size > 0.0)) throw InputError("emboss: --size must be a positive number");
  if (auto m = args.value("--mapping")) item.mapping = parse_mapping(*m);
  if (auto ls = args.number("--line-spacing")) item.line_spacing = *ls;
  if (!(item.line_spacing > 0.0)) throw InputError("emboss: --line-spacing must be a positive number");
  auto offset = args.number("--offset");
  if (item.fit && !offset)
    throw InputError("emboss: --fit needs an explicit --offset (the size is not known before)");
  item.offset = offset.value_or(0.1 * item.size);
  item.text_only = args.flag("--text-only");
  item.start = args.number("--start", 0.0);
  if (auto a = args.value("--align")) item.align = parse_align(*a);
  item.spacing = args.number("--spacing", 0.0);
  item.samples = args.integer("--samples", 4);
  if (item.samples < 1) throw InputError("emboss: --samples must be at least 1");
  if (auto n = args.value("--normal-mode")) item.normal_mode = parse_offset_normals(*n);
  item.closed = args.flag("--closed");
  const bool allow_intersections = args.flag("--allow-intersections");
  OutputPaths out;
  out.mesh = args.value("--out").value_or("");
  out.outlines = args.value("--outlines").value_or("");
  out.report = args.value("--report").value_or("");
  out.project = args.value("--save-project").value_or("");
  const LengthUnit unit = parse_length_unit(args.value("--unit").value_or("mm"));
  const PrintChecks print = read_print_checks(args);
  args.finish();

  item.curve = parse_curve_points(curve_text, "emboss --curve");
  if (item.curve.size() < 2)
    throw InputError("emboss: --curve needs at least two points \"X,Y,Z;X,Y,Z\"");
  check_output_paths(out);

  auto mesh = load_pipeline_mesh(mesh_path);
  FontCache fonts;
  PipelineOptions opt;
  opt.point_name = [](size_t, size_t p) { return "--curve point " + std::to_string(p + 1); };
  opt.text_parts = wants_text_parts(out);
  apply_print_checks(print, unit, opt);
  PipelineResult result = run_pipeline(*mesh, {item}, fonts, opt);
  result.report.times.load_ms = mesh->load_ms;
  refuse_invalid_solid(result, allow_intersections);
  refuse_unprintable(result, print.strict);

  Project project;
  project.mesh = std::filesystem::absolute(mesh_path);
  project.items.push_back(with_snapped_curve(mesh->geometry, item, result.items[0]));
  project.unit = unit;
  write_outputs(out, *mesh, result, project);
  for (const std::string& w : result.report.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::printf("%s\n", summary_line(result, out).c_str());
  return 0;
}

}  // namespace

GEOTEXT_VERB("emboss", "text along a curve on a mesh: emboss, engrave, imprint or text only",
             kHelp, &run_emboss);

}  // namespace geotext::cli
