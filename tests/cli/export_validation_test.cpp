// External validators on `geotext emboss` outputs: the GLB and glTF pass Khronos'
// glTF-Validator with 0 errors, the STL passes admesh with nothing to repair.
// Tools are optional; each test skips cleanly without its tool:
//   glTF-Validator: node plus the npm package `gltf-validator`, found at
//     $GEOTEXT_GLTF_VALIDATOR (the package folder), else
//     $GEOTEXT_TOOLS_DIR/node_modules/gltf-validator (scripts/test.sh installs it there);
//   admesh: $GEOTEXT_ADMESH, else `admesh` on PATH (Debian package admesh).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>

#include "core/export/save_mesh.h"
#include "core/mesh/make_shapes.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;

struct Shell {
  int exit_code = -1;
  std::string out;
};

Shell shell(const std::string& cmd) {
  Shell r;
  std::FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

bool have(const std::string& program) {
  return shell("command -v '" + program + "' >/dev/null").exit_code == 0;
}

// Embosses "GeoText" on a closed box and writes OUT in the temp folder.
fs::path emboss_to(const fs::path& dir, const std::string& out, const std::string& extra = "") {
  save_mesh(dir / "box.ply", make_box({.size = {4, 4, 1}, .subdivisions = 8}));
  auto r = test::run_geotext("emboss --mesh '" + (dir / "box.ply").string() +
                             "' --text GeoText --curve '-1.8,0,0.5;0,0.2,0.5;1.8,0,0.5'"
                             " --size 0.6 --offset 0.05 " + extra + " --out '" +
                             (dir / out).string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir / out;
}

void expect_valid_gltf(const std::string& name, const std::string& extra) {
  if (test::gltf_validator_module().empty())
    GTEST_SKIP() << "glTF-Validator not available (set GEOTEXT_GLTF_VALIDATOR or "
                    "GEOTEXT_TOOLS_DIR; see tests/tools/validate_gltf.js)";
  auto dir = test::make_temp_dir("gltf_valid");
  fs::path file = emboss_to(dir, name, extra);
  const test::CommandResult v = test::run_gltf_validator(file);
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("\"numErrors\": 0"), std::string::npos) << v.out;
  fs::remove_all(dir);
}

TEST(ExportValidation, GlbPassesGltfValidator) { expect_valid_gltf("out.glb", ""); }
TEST(ExportValidation, GltfPassesGltfValidator) { expect_valid_gltf("out.gltf", ""); }
TEST(ExportValidation, TextOnlyGlbPassesGltfValidator) {
  expect_valid_gltf("text.glb", "--text-only");
}

// admesh prints "Edges fixed : N", "Backwards edges : N", ... for what it had to repair.
int admesh_count(const std::string& report, const std::string& field) {
  std::smatch m;
  std::regex re(field + R"(\s*:\s*([0-9]+))");
  return std::regex_search(report, m, re) ? std::stoi(m[1]) : -1;
}

TEST(ExportValidation, StlPassesAdmesh) {
  std::string admesh = env("GEOTEXT_ADMESH");
  if (admesh.empty()) admesh = "admesh";
  if (!have(admesh)) GTEST_SKIP() << "admesh not installed (Debian package admesh)";
  auto dir = test::make_temp_dir("stl_valid");
  for (const char* extra : {"", "--text-only", "--offset -0.05"}) {
    SCOPED_TRACE(extra);
    fs::path file = emboss_to(dir, "out.stl", extra);
    Shell a = shell("'" + admesh + "' '" + file.string() + "'");
    ASSERT_EQ(a.exit_code, 0) << a.out;
    // The box with its text is one part; the text-only solid is one part per letter.
    EXPECT_EQ(admesh_count(a.out, "Number of parts"), std::string(extra) == "--text-only" ? 7 : 1)
        << a.out;
    EXPECT_EQ(admesh_count(a.out, "Degenerate facets"), 0) << a.out;
    EXPECT_EQ(admesh_count(a.out, "Edges fixed"), 0) << a.out;
    EXPECT_EQ(admesh_count(a.out, "Facets removed"), 0) << a.out;
    EXPECT_EQ(admesh_count(a.out, "Facets added"), 0) << a.out;
    EXPECT_EQ(admesh_count(a.out, "Facets reversed"), 0) << a.out;
    EXPECT_EQ(admesh_count(a.out, "Backwards edges"), 0) << a.out;
    EXPECT_EQ(admesh_count(a.out, "Normals fixed"), 0) << a.out;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace geotext
