// A small command-line reader for the CLI verbs. Options are consumed as a verb asks for
// them, so a verb declares its flags by reading them; finish() then rejects anything left
// over with a message naming the unknown option.
#pragma once

#include <optional>
#include <string>
#include <string_view>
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

}  // namespace geotext::cli
