// Entry of the interactive editor and of `geotext --screenshot`: parses the command line,
// opens the GLFW window with an OpenGL 3.3 core context, sets up Dear ImGui and runs the
// plain explicit main loop (poll, update, draw, swap).
#include "editor/gui/run_editor.h"

#include <epoxy/gl.h>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <tuple>
#include <optional>
#include <string>
#include <vector>

#include "core/base/errors.h"
#include "editor/app/autosave.h"
#include "editor/cli/args.h"
#include "editor/gui/editor_app.h"

namespace geotext::gui {
namespace fs = std::filesystem;

namespace {

struct EditorArgs {
  std::optional<fs::path> input;
  std::optional<fs::path> screenshot;
  int width = 1600, height = 1000;
  std::optional<float> crease_degrees;  // View > Crease angle
};

EditorArgs parse_args(const std::vector<std::string>& args) {
  EditorArgs a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& t = args[i];
    auto next = [&](const char* what) -> std::string {
      if (i + 1 >= args.size()) throw InputError(std::string(what) + " needs a value");
      return args[++i];
    };
    if (t == "--screenshot") {
      a.screenshot = next("--screenshot");
    } else if (t == "--size") {
      std::tie(a.width, a.height) = cli::parse_image_size(next("--size"), "--size", 16, 8192, "1600x1000");
    } else if (t == "--crease") {
      const std::string v = next("--crease");
      char* end = nullptr;
      const double deg = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(deg >= 0.0 && deg <= 180.0))
        throw InputError("--crease must be an angle in degrees from 0 to 180 (180: every edge "
                         "shaded smooth), e.g. 40 (got '" + v + "')");
      a.crease_degrees = static_cast<float>(deg);
    } else if (t.rfind("--", 0) == 0) {
      throw InputError("unknown option '" + t + "'; see geotext --help");
    } else if (!a.input) {
      a.input = t;
    } else {
      throw InputError("more than one file given ('" + a.input->string() + "' and '" + t + "')");
    }
  }
  if (a.input) {
    std::error_code ec;
    if (!fs::exists(*a.input, ec)) throw IoError("no such file: " + a.input->string());
  }
  return a;
}

// The bundled bunny: in the source tree, next to the executable, or installed in
// ../share/geotext/assets.
std::optional<fs::path> default_mesh() {
  std::vector<fs::path> candidates = {fs::path(GEOTEXT_ASSETS_DIR) / "bunny.ply"};
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / "assets" / "bunny.ply");
    candidates.push_back(exe.parent_path().parent_path() / "share" / "geotext" / "assets" / "bunny.ply");
  }
  for (const auto& c : candidates)
    if (fs::exists(c, ec)) return c;
  return std::nullopt;
}

void glfw_error(int code, const char* text) {
  std::fprintf(stderr, "geotext: GLFW error %d: %s\n", code, text);
}

EditorApp* g_app = nullptr;
void key_callback(GLFWwindow*, int key, int, int action, int mods) {
  if (g_app && action == GLFW_PRESS) g_app->on_key(key, mods);
}
// Debian's ImGui 1.86 backend turns key events into io.KeysDown, which ImGui reads once a
// frame: a key pressed and released between two frames (a quick tap while a frame is slow,
// or synthetic input) would never reach a widget, e.g. Ctrl+A or Backspace in a text field.
// So once a key has been pressed since the last frame, every release is held back until the
// next one: the press is seen, and so are the modifiers held with it (a Ctrl+A whose Ctrl
// went down a frame before the A must not lose its Ctrl).
struct HeldRelease {
  int key, scancode, mods;
};
bool g_pressed_since_frame = false;
std::vector<HeldRelease> g_held_releases;

void imgui_key_callback(GLFWwindow* window, int key, int scancode, int action, int mods) {
  if (action == GLFW_RELEASE && g_pressed_since_frame) {
    g_held_releases.push_back({key, scancode, mods});
    return;
  }
  if (action == GLFW_PRESS) g_pressed_since_frame = true;
  ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
}

// Called once per frame, before the frame polls its events.
void release_held_keys(GLFWwindow* window) {
  std::vector<HeldRelease> held;
  held.swap(g_held_releases);
  g_pressed_since_frame = false;
  for (const auto& r : held)
    ImGui_ImplGlfw_KeyCallback(window, r.key, r.scancode, GLFW_RELEASE, r.mods);
}

void drop_callback(GLFWwindow*, int count, const char** paths) {
  if (!g_app) return;
  std::vector<std::string> p(paths, paths + count);
  g_app->on_drop(p);
}

struct GlfwSession {
  GlfwSession() {
    glfwSetErrorCallback(glfw_error);
    if (!glfwInit())
      throw InputError("cannot start the window system (no display?); the editor needs X11 "
                       "or Wayland, or run it under xvfb-run");
  }
  ~GlfwSession() { glfwTerminate(); }
};

}  // namespace

int run_editor(const std::vector<std::string>& args) {
  EditorArgs a = parse_args(args);
  if (!a.input) a.input = default_mesh();
  const bool headless = a.screenshot.has_value();
  if (headless && !a.input)
    throw InputError("--screenshot needs a mesh or project (the bundled bunny was not found)");

  GlfwSession glfw;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  if (headless) glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(a.width, a.height, "GeoText", nullptr, nullptr);
  if (!window)
    throw InputError("cannot open an OpenGL 3.3 core window; check the graphics driver");
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  static std::string ini = (editor::default_recovery_path().parent_path() / "imgui.ini").string();
  io.IniFilename = headless ? nullptr : ini.c_str();
  const char* ui_font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (fs::exists(ui_font)) io.Fonts->AddFontFromFileTTF(ui_font, 15.0f);
  ImGui::StyleColorsDark();
  // Installed before the ImGui backend, which chains to it.
  glfwSetKeyCallback(window, key_callback);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  glfwSetKeyCallback(window, imgui_key_callback);  // in front of the backend's own
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int rc = 0;
  {
    EditorApp app(window, !headless);
    g_app = &app;
    glfwSetDropCallback(window, drop_callback);
    if (a.crease_degrees) app.set_crease_degrees(*a.crease_degrees);
    if (headless) {
      app.open_now(*a.input);
      app.settle();
      app.write_scene_png(*a.screenshot, a.width, a.height);
    } else {
      app.offer_recovery();
      if (a.input) app.open_async(*a.input);
      while (!app.wants_quit()) {
        release_held_keys(window);
        app.frame();
      }
      app.shutdown();
    }
    g_app = nullptr;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  return rc;
}

}  // namespace geotext::gui
