// `geotext build PROJECT.json` (docs/CLI.md "build"): rebuilds a saved project headless
// with the same one-call pipeline the editor uses (core/project/pipeline.h).
#include <cstdio>

#include "core/base/errors.h"
#include "core/project/pipeline.h"
#include "core/project/project.h"
#include "core/project/write_outputs.h"
#include "editor/cli/print_checks.h"
#include "editor/cli/verb.h"

namespace geotext::cli {
namespace {

const char* kHelp = R"(geotext build PROJECT.json [--out OUT] [--outlines OUT.json] [--report R.json]
                     [--unit U] [--min-feature W] [--min-height H] [--strict]
                     [--allow-intersections]

Rebuilds every text item of a project file (docs/CLI.md, "project file") on its mesh and
writes the result. The mesh path in the project is relative to the project file. Curve
points whose stored face and barycentrics do not fit the mesh (it was re-exported or
edited) re-snap from their stored position; the report lists each point's distance.

  --out OUT             the result: .glb/.gltf (base and text as separate primitives and
                        materials), .3mf (base and text as separate parts, for slicers),
                        .obj, .ply, .stl, .off
  --unit U              what one mesh unit is, for the 3MF: mm, cm, m, in, ft, um
                        (default: the project's "unit", else mm)
  --min-feature W, --min-height H, --strict
                        printability findings, as for emboss
  --outlines OUT.json   the mapped outlines of every item (see docs/CLI.md)
  --report R.json       timings per stage, counts, shifts, warnings, output check
  --allow-intersections write the result even when the exact check finds that it
                        intersects itself, another item or the mesh (with a warning)

Items are built independently on the untouched mesh and merged; two items whose text
covers a common face are refused, and either every item is text-only or none is.
A result that intersects is refused with a message naming the item, the glyph, what it
meets and the largest valid offset, and no file is written.
All outputs are written only when everything succeeded; on an error none is left.
Exit code 0 on success, 1 on bad input with one message on stderr.)";

int run_build(Args& args) {
  auto project_path = args.positional();
  if (!project_path) throw InputError("build: missing PROJECT.json (see geotext build --help)");
  OutputPaths out;
  out.mesh = args.value("--out").value_or("");
  out.outlines = args.value("--outlines").value_or("");
  out.report = args.value("--report").value_or("");
  const bool allow_intersections = args.flag("--allow-intersections");
  const auto unit = args.value("--unit");
  const PrintChecks print = read_print_checks(args);
  args.finish();

  Project project = load_project(*project_path);
  if (unit) project.unit = parse_length_unit(*unit);
  if (project.items.empty())
    throw InputError(*project_path + ": the project has no items to build");
  check_output_paths(out);

  auto mesh = load_pipeline_mesh(project.mesh);
  FontCache fonts;
  PipelineOptions opt;
  opt.text_parts = wants_text_parts(out);
  apply_print_checks(print, project.unit, opt);
  PipelineResult result = run_pipeline(*mesh, project.items, fonts, opt);
  result.report.times.load_ms = mesh->load_ms;
  refuse_invalid_solid(result, allow_intersections);
  refuse_unprintable(result, print.strict);
  write_outputs(out, *mesh, result, project);
  for (const std::string& w : result.report.warnings)
    std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::printf("%s\n", summary_line(result, out).c_str());
  return 0;
}

}  // namespace

GEOTEXT_VERB("build", "rebuild a project file (text items on a mesh) headless", kHelp,
             &run_build);

}  // namespace geotext::cli
