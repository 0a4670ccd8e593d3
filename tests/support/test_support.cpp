#include "tests/support/test_support.h"

#include <sys/wait.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <vector>
#include <unistd.h>

namespace geotext::test {

std::filesystem::path source_dir() { return GEOTEXT_SOURCE_DIR; }
std::filesystem::path assets_dir() { return source_dir() / "assets"; }

std::filesystem::path test_meshes_location() {
  const char* env = std::getenv("GEOTEXT_TEST_MESHES");
  if (env && *env) return env;
  return source_dir().parent_path() / "shared" / "meshes";
}

std::filesystem::path test_meshes_dir() {
  std::filesystem::path p = test_meshes_location();
  std::error_code ec;
  return std::filesystem::is_directory(p, ec) ? p : std::filesystem::path();
}

namespace {

// Every folder make_temp_dir made, removed when the test program exits (a test that fails
// half way leaves nothing behind either).
struct TempDirs {
  std::mutex mutex;
  std::vector<std::filesystem::path> dirs;
  ~TempDirs() {
    for (const auto& d : dirs) {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  }
};

}  // namespace

std::filesystem::path make_temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  static TempDirs made;
  auto dir = std::filesystem::temp_directory_path() /
             ("geotext_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::lock_guard<std::mutex> lock(made.mutex);
  made.dirs.push_back(dir);
  return dir;
}

static std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs a shell command line with stdin from /dev/null, capturing stdout and stderr.
static CommandResult run_command(const std::string& command) {
  auto dir = make_temp_dir("cmd");
  std::string cmd = command + " >'" + (dir / "out").string() + "' 2>'" + (dir / "err").string() +
                    "' </dev/null";
  int status = std::system(cmd.c_str());
  CommandResult r;
  if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

CommandResult run_geotext(const std::string& arguments) {
  return run_command(std::string("'") + GEOTEXT_BINARY + "' " + arguments);
}

std::filesystem::path gltf_validator_module() {
  std::filesystem::path dir;
  if (const char* v = std::getenv("GEOTEXT_GLTF_VALIDATOR"); v && *v) dir = v;
  else if (const char* t = std::getenv("GEOTEXT_TOOLS_DIR"); t && *t)
    dir = std::filesystem::path(t) / "node_modules" / "gltf-validator";
  std::error_code ec;
  if (dir.empty() || !std::filesystem::exists(dir / "package.json", ec)) return {};
  if (std::system("command -v node >/dev/null 2>&1") != 0) return {};
  return dir;
}

CommandResult run_gltf_validator(const std::filesystem::path& file, bool no_warnings) {
  return run_command("node '" + (source_dir() / "tests/tools/validate_gltf.js").string() + "' " +
                     (no_warnings ? "--no-warnings " : "") + "'" +
                     gltf_validator_module().string() + "' '" + file.string() + "'");
}

}  // namespace geotext::test
