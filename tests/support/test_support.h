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
// A fresh empty directory under the system temp dir, unique per call.
std::filesystem::path make_temp_dir(const std::string& tag);

struct CommandResult {
  int exit_code = -1;   // the process exit status; -1 if it died from a signal
  std::string out;      // captured stdout
  std::string err;      // captured stderr
};
// Runs the built `geotext` binary with the given argument string (shell-quoted by caller).
CommandResult run_geotext(const std::string& arguments);

}  // namespace geotext::test
