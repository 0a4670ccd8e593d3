// The printability options of `emboss` and `build` (docs/CLI.md, "--min-feature"): read once,
// applied to the pipeline in the project's unit.
#pragma once

#include "core/base/length_unit.h"
#include "core/project/pipeline.h"
#include "editor/cli/args.h"

namespace geotext::cli {

struct PrintChecks {
  double min_feature = 0, min_height = 0;  // mesh units; 0: not given
  bool strict = false;                     // any finding exits 1, nothing written
};

// --min-feature W, --min-height H (mesh units, > 0), --strict.
PrintChecks read_print_checks(Args& args);

// Sets options.min_feature / min_height / unit_suffix. --strict without a value checks the
// defaults: a 0.4 mm feature (a common nozzle) and two 0.2 mm layers of height.
void apply_print_checks(const PrintChecks& checks, LengthUnit unit, PipelineOptions& options);

// Throws InputError listing the findings when `strict` and there are any.
void refuse_unprintable(const PipelineResult& result, bool strict);

}  // namespace geotext::cli
