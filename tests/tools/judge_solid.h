// geotext_check_solid (tests/tools/check_solid.cpp, CGAL alone) run on a mesh file from the
// tests: its one-line JSON verdict (null when it could not run, discarded when it printed no JSON).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace geotext::test {

// `out` takes the checker's output (a scratch file the caller owns).
inline nlohmann::json judge_solid(const std::filesystem::path& mesh, const std::filesystem::path& out) {
  const std::string cmd = std::string("'") + GEOTEXT_CHECK_SOLID + "' '" + mesh.string() + "' >'" +
                          out.string() + "' 2>&1";
  if (std::system(cmd.c_str()) == -1) return nlohmann::json();
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  return nlohmann::json::parse(line, nullptr, false);
}

}  // namespace geotext::test
