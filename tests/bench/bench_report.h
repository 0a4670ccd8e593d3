// Turns the paper comparison's results (paper_bench's results.json) into what people read:
// the markdown of the three BENCHMARKS.md sections this benchmark owns ("Paper comparison",
// "Boolean baseline", "Scaling"), the log-log scaling plot as a gnuplot script, and the
// fitted slope of every stage against the face count. Pure functions of the JSON, so the
// documents can be regenerated from a saved results.json.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace geotext::bench {

// Least-squares slope of log10(ms) against log10(faces) for each stage of each series,
// and the performance target checks, added to `results` under "fits" and "targets".
void add_fits_and_targets(nlohmann::json& results);

struct ReportText {
  std::string paper_comparison;  // body of "## Paper comparison" (without the heading)
  std::string boolean_baseline;  // body of "## Boolean baseline"
  std::string scaling;           // body of "## Scaling"
  std::string gnuplot;           // complete gnuplot script writing `png_path`
};
// `png_name` is the plot's file name as the script writes it and the markdown links it
// (relative to docs/), e.g. "benchmarks/scaling.png".
ReportText make_report(const nlohmann::json& results, const std::string& png_path,
                       const std::string& png_link);

// Replaces the generated part of section `heading` ("## Scaling") in the markdown file at
// `doc` with `body`, between the markers <!-- paper_bench:KEY begin/end -->. A missing
// section is appended with its heading; a missing file is created with a top heading.
// Text outside the markers (hand-written notes, other helpers' sections) is kept. Written
// to a temporary file and renamed.
void splice_section(const std::filesystem::path& doc, const std::string& heading,
                    const std::string& key, const std::string& body);

}  // namespace geotext::bench
