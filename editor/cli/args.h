// A small command-line reader for the CLI verbs. Options are consumed as a verb asks for
// them, so a verb declares its flags by reading them; finish() then rejects anything left
// over with a message naming the unknown option.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/types.h"
#include "core/project/project.h"

namespace geotext::cli {

class Args {
 public:
  Args(std::string command, std::vector<std::string> tokens);

  const std::string& command() const { return command_; }  // e.g. "geodesic trace"
  bool help_requested() const;                              // --help or -h anywhere

  bool flag(std::string_view name);                               // --json
  std::optional<std::string> value(std::string_view name);        // --out X or --out=X
  std::string required(std::string_view name);                    // throws InputError if absent
  double number(std::string_view name, double fallback);          // throws on a non-number
  std::optional<double> number(std::string_view name);
  int integer(std::string_view name, int fallback);
  std::optional<Vec3> vec3(std::string_view name);                // "X,Y,Z"
  // The next positional argument (not starting with "--"), consumed; nullopt if none.
  std::optional<std::string> positional();
  // Throws InputError for any token not consumed: unknown options or extra arguments.
  void finish() const;

 private:
  std::string command_;
  std::vector<std::string> tokens_;
  std::vector<bool> used_;
};

// "X,Y,Z" -> Vec3; `what` names the value in the error message.
Vec3 parse_vec3(std::string_view text, std::string_view what);
// "X,Y,Z;X,Y,Z;..." -> points; `what` names the value in the error message.
std::vector<Vec3> parse_points(std::string_view text, std::string_view what);
// The same points as a project item's curve, each to be snapped from its position.
std::vector<ProjectCurvePoint> parse_curve_points(std::string_view text, std::string_view what);
double parse_number(std::string_view text, std::string_view what);
// What an item lays out, from `--text T` or `--svg LOGO.svg` (exactly one; the logo path made
// absolute); `verb` begins the messages ("emboss: give either --text or --svg, not both").
void read_text_or_logo(Args& args, std::string_view verb, ProjectItem& item);
// An image size "WxH" (or "WXH"), each side min_px..max_px; `what` names the option and
// `example` shows a good value in the message.
std::pair<int, int> parse_image_size(std::string_view text, std::string_view what, int min_px,
                                     int max_px, std::string_view example);

}  // namespace geotext::cli
