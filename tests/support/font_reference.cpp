#include "tests/support/font_reference.h"

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.h"

namespace geotext::test {
namespace {

std::string run_capture(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) {
    status = -1;
    return out;
  }
  char buf[65536];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  status = ::pclose(pipe);
  return out;
}

// Debian's interpreter first: python3-fonttools installs there, while a python3 earlier on
// PATH (a virtual environment, pyenv) may not have it.
std::string python_with_fonttools() {
  for (const char* python : {"/usr/bin/python3", "python3"}) {
    int status = 0;
    run_capture(std::string("'") + python + "' -c 'import fontTools' 2>/dev/null", status);
    if (status == 0) return python;
  }
  return "";
}

SegmentKind kind_of(const std::string& k) {
  return k == "line" ? SegmentKind::Line : k == "quadratic" ? SegmentKind::Quadratic : SegmentKind::Cubic;
}

}  // namespace

std::optional<FontReference> read_font_reference(const std::string& font_file, int face_index,
                                                 const std::vector<uint32_t>& glyph_ids, std::string& why,
                                                 const std::string& location) {
  static const std::string python = python_with_fonttools();
  if (python.empty()) {
    why = "no python3 with fontTools (Debian: python3-fonttools) to read the font independently";
    return std::nullopt;
  }
  std::string cmd = "'" + python + "' '" + (source_dir() / "tests/tools/font_outline.py").string() + "' ";
  if (!location.empty()) cmd += "--location '" + location + "' ";
  cmd += "'" + font_file + "' " + std::to_string(face_index);
  for (uint32_t id : glyph_ids) cmd += " " + std::to_string(id);
  int status = 0;
  const std::string out = run_capture(cmd, status);
  if (status != 0) {
    why = "tests/tools/font_outline.py failed on '" + font_file + "' (status " + std::to_string(status) + ")";
    return std::nullopt;
  }
  const nlohmann::json j = nlohmann::json::parse(out);
  FontReference ref;
  ref.units_per_em = j.at("units_per_em").get<int>();
  for (const auto& [id, contours] : j.at("glyphs").items()) {
    std::vector<ReferenceContour>& glyph = ref.glyphs[static_cast<uint32_t>(std::stoul(id))];
    for (const auto& c : contours) {
      ReferenceContour rc;
      for (const auto& s : c) {
        ReferenceSegment seg;
        seg.kind = kind_of(s.at("kind").get<std::string>());
        for (const auto& p : s.at("points")) seg.points.emplace_back(p[0].get<double>(), p[1].get<double>());
        rc.push_back(std::move(seg));
      }
      glyph.push_back(std::move(rc));
    }
  }
  return ref;
}

double outline_mismatch(const std::vector<std::vector<Segment>>& got, const std::vector<ReferenceContour>& ref,
                        int units_per_em, std::string* detail) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<const Segment*> pool;
  for (const auto& c : got)
    for (const Segment& s : c) pool.push_back(&s);
  size_t ref_count = 0;
  for (const auto& c : ref) ref_count += c.size();
  if (pool.size() != ref_count) {
    if (detail) *detail = std::to_string(pool.size()) + " segments, the font has " + std::to_string(ref_count);
    return inf;
  }
  const double upem = units_per_em;
  double worst = 0.0;
  for (size_t ci = 0; ci < ref.size(); ++ci)
    for (size_t si = 0; si < ref[ci].size(); ++si) {
      const ReferenceSegment& r = ref[ci][si];
      const size_t n = r.points.size();
      double best = inf;
      for (const Segment* s : pool) {
        if (s->kind != r.kind || static_cast<size_t>(s->point_count()) != n) continue;
        double fwd = 0.0, bwd = 0.0;
        for (size_t k = 0; k < n; ++k) {
          const Vec2 q = r.points[k] / upem;
          fwd = std::max(fwd, glm::length(s->p[k] - q));
          bwd = std::max(bwd, glm::length(s->p[n - 1 - k] - q));
        }
        best = std::min({best, fwd, bwd});
      }
      if (best == inf && detail) *detail = "contour " + std::to_string(ci) + " segment " + std::to_string(si) + " has no counterpart";
      worst = std::max(worst, best);
    }
  return worst;
}

}  // namespace geotext::test
