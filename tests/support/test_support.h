// Helpers shared by the test suites: paths to the repository, the test meshes and the built
// binary; temporary directories; running the CLI.
#pragma once

#include <filesystem>
#include <string>

namespace geotext::test {

std::filesystem::path source_dir();
std::filesystem::path assets_dir();
// Where the scanned test meshes are looked for, read at run time: $GEOTEXT_TEST_MESHES when
// set and not empty, else ../shared/meshes beside the checkout.
std::filesystem::path test_meshes_location();
// test_meshes_location() when it is a folder; an empty path otherwise (tests then GTEST_SKIP,
// naming test_meshes_location()).
std::filesystem::path test_meshes_dir();
// A fresh empty directory under the system temp dir, unique per call; removed with all it
// holds when the test program exits.
std::filesystem::path make_temp_dir(const std::string& tag);

struct CommandResult {
  int exit_code = -1;   // the process exit status; -1 if it died from a signal
  std::string out;      // captured stdout
  std::string err;      // captured stderr
};
// Runs the built `geotext` binary with the given argument string (shell-quoted by caller).
CommandResult run_geotext(const std::string& arguments);

// The installed npm package gltf-validator: $GEOTEXT_GLTF_VALIDATOR (the package folder), else
// $GEOTEXT_TOOLS_DIR/node_modules/gltf-validator (scripts/test.sh installs it there). Empty
// when that folder has no package.json or `node` is not on PATH (tests then GTEST_SKIP).
std::filesystem::path gltf_validator_module();
// Runs tests/tools/validate_gltf.js with that module on `file`: exit 0 when the file has no
// errors (no_warnings: and no warnings), 1 when it has, 2 when the validator could not run;
// `out` holds the validator's JSON report.
CommandResult run_gltf_validator(const std::filesystem::path& file, bool no_warnings = false);

}  // namespace geotext::test
