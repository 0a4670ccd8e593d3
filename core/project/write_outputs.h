// Writing what one `geotext emboss` / `geotext build` run produced: the output mesh, the
// outlines, the project and the report, all or nothing. Every path is checked before the
// pipeline runs (check_output_paths), and on any failure while writing, every file this
// call created is removed again, so an error never leaves an output behind.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/project/pipeline.h"
#include "core/project/project.h"

namespace geotext {

struct OutputPaths {
  std::filesystem::path mesh;      // --out: format from the extension; empty = none
  std::filesystem::path outlines;  // --outlines OUT.json
  std::filesystem::path report;    // --report R.json
  std::filesystem::path project;   // --save-project P.json
};

// Fails early, before any work: an unknown mesh extension, a folder that does not exist or
// is not writable, a path that is a directory, or two outputs on the same file. IoError
// names the option and the path.
void check_output_paths(const OutputPaths& paths);

// True when paths.mesh is a .3mf: run the pipeline with PipelineOptions::text_parts, since
// the 3MF keeps the text as its own part (core/project/model_parts.h).
bool wants_text_parts(const OutputPaths& paths);

// Writes the requested files. The report is written last, with export_ms and the list of
// files filled in (report.outputs and report.times.export_ms are updated in `result`).
// `project` holds the items as built (a 3MF's parts, unit and metadata come from it) and is
// saved to paths.project when that is given.
void write_outputs(const OutputPaths& paths, const PipelineMesh& mesh, PipelineResult& result,
                   const Project& project);

// Throws InputError with report.invalid_reason when the result is not a valid solid,
// unless `allow` (the CLI's --allow-intersections): nothing invalid is written silently.
void refuse_invalid_solid(const PipelineResult& result, bool allow);

// One line for stdout: what was built and written, the output check, the total time.
std::string summary_line(const PipelineResult& result, const OutputPaths& paths);

}  // namespace geotext
