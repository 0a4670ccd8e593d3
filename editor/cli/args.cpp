#include "editor/cli/args.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/base/errors.h"

namespace geotext::cli {

Args::Args(std::string command, std::vector<std::string> tokens)
    : command_(std::move(command)), tokens_(std::move(tokens)), used_(tokens_.size(), false) {}

bool Args::help_requested() const {
  for (const auto& t : tokens_)
    if (t == "--help" || t == "-h") return true;
  return false;
}

bool Args::flag(std::string_view name) {
  bool found = false;
  for (size_t i = 0; i < tokens_.size(); ++i)
    if (!used_[i] && tokens_[i] == name) used_[i] = found = true;
  return found;
}

std::optional<std::string> Args::value(std::string_view name) {
  std::optional<std::string> result;
  for (size_t i = 0; i < tokens_.size(); ++i) {
    if (used_[i]) continue;
    const std::string& t = tokens_[i];
    if (t == name) {
      if (i + 1 >= tokens_.size())
        throw InputError(command_ + ": option " + std::string(name) + " needs a value");
      used_[i] = used_[i + 1] = true;
      result = tokens_[i + 1];
      ++i;
    } else if (t.size() > name.size() && t.compare(0, name.size(), name) == 0 &&
               t[name.size()] == '=') {
      used_[i] = true;
      result = t.substr(name.size() + 1);
    }
  }
  return result;
}

std::string Args::required(std::string_view name) {
  auto v = value(name);
  if (!v) throw InputError(command_ + ": missing required option " + std::string(name) +
                           " (see geotext " + command_ + " --help)");
  return *v;
}

std::optional<double> Args::number(std::string_view name) {
  auto v = value(name);
  if (!v) return std::nullopt;
  return parse_number(*v, command_ + " " + std::string(name));
}

double Args::number(std::string_view name, double fallback) {
  return number(name).value_or(fallback);
}

int Args::integer(std::string_view name, int fallback) {
  auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  errno = 0;
  long n = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || errno == ERANGE || n < -2147483647L || n > 2147483647L)
    throw InputError(command_ + ": " + std::string(name) + " expects an integer, got '" + *v + "'");
  return static_cast<int>(n);
}

std::optional<Vec3> Args::vec3(std::string_view name) {
  auto v = value(name);
  if (!v) return std::nullopt;
  return parse_vec3(*v, command_ + " " + std::string(name));
}

std::optional<std::string> Args::positional() {
  for (size_t i = 0; i < tokens_.size(); ++i) {
    if (used_[i]) continue;
    if (tokens_[i].rfind("--", 0) == 0) continue;
    used_[i] = true;
    return tokens_[i];
  }
  return std::nullopt;
}

void Args::finish() const {
  for (size_t i = 0; i < tokens_.size(); ++i) {
    if (used_[i]) continue;
    const std::string& t = tokens_[i];
    if (t.rfind("--", 0) == 0)
      throw InputError(command_ + ": unknown option " + t + " (see geotext " + command_ + " --help)");
    throw InputError(command_ + ": unexpected argument '" + t + "' (see geotext " + command_ + " --help)");
  }
}

void read_text_or_logo(Args& args, std::string_view verb, ProjectItem& item) {
  const std::string v(verb);
  const auto text = args.value("--text");
  const auto svg = args.value("--svg");
  if (text && svg) throw InputError(v + ": give either --text or --svg, not both");
  if (!text && !svg) throw InputError(v + ": give the text (--text T) or a logo (--svg LOGO.svg)");
  if (svg && svg->empty()) throw InputError(v + ": --svg needs a file name");
  item.text = text.value_or("");
  if (svg) item.svg = std::filesystem::absolute(*svg).lexically_normal();
}

std::pair<int, int> parse_image_size(std::string_view text, std::string_view what, int min_px,
                                     int max_px, std::string_view example) {
  const std::string t(text);
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(t.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < min_px || h < min_px || w > max_px || h > max_px)
    throw InputError(std::string(what) + " must be WxH with " + std::to_string(min_px) + ".." +
                     std::to_string(max_px) + " pixels each, e.g. " + std::string(example) +
                     " (got '" + t + "')");
  return {w, h};
}

double parse_number(std::string_view text, std::string_view what) {
  std::string s(text);
  char* end = nullptr;
  errno = 0;
  double d = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d))
    throw InputError(std::string(what) + " expects a finite number, got '" + s + "'");
  return d;
}

Vec3 parse_vec3(std::string_view text, std::string_view what) {
  Vec3 v;
  size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    size_t comma = text.find(',', start);
    if ((k < 2) != (comma != std::string_view::npos))
      throw InputError(std::string(what) + " expects X,Y,Z, got '" + std::string(text) + "'");
    auto part = text.substr(start, k < 2 ? comma - start : std::string_view::npos);
    v[k] = parse_number(part, what);
    start = comma + 1;
  }
  return v;
}

std::vector<Vec3> parse_points(std::string_view text, std::string_view what) {
  std::vector<Vec3> points;
  size_t start = 0;
  while (start <= text.size()) {
    size_t semi = text.find(';', start);
    auto part = text.substr(start, semi == std::string_view::npos ? std::string_view::npos : semi - start);
    if (!part.empty())
      points.push_back(parse_vec3(part, std::string(what) + " point " + std::to_string(points.size() + 1)));
    if (semi == std::string_view::npos) break;
    start = semi + 1;
  }
  return points;
}

std::vector<ProjectCurvePoint> parse_curve_points(std::string_view text, std::string_view what) {
  std::vector<ProjectCurvePoint> out;
  for (const Vec3& p : parse_points(text, what)) {
    ProjectCurvePoint cp;
    cp.position = p;
    out.push_back(cp);
  }
  return out;
}

}  // namespace geotext::cli
