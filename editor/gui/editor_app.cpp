#include "editor/gui/editor_app.h"

#include <epoxy/gl.h>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>

#include "core/base/errors.h"
#include "core/mesh/load_mesh.h"
#include "core/project/base_check.h"
#include "editor/app/commands.h"

namespace geotext::gui {
namespace fs = std::filesystem;
using editor::EditorDocument;

EditorApp::EditorApp(GLFWwindow* window, bool interactive)
    : window_(window),
      interactive_(interactive),
      recent_(editor::default_recovery_path().parent_path() / "recent.txt") {
  renderer_ = std::make_unique<SceneRenderer>();
  if (interactive_) {
    autosave_ = std::make_unique<editor::Autosaver>(editor::default_recovery_path(), 3.0);
    recent_.load();
    frame_log_ = editor::FrameLog::from_env();
  }
}

EditorApp::~EditorApp() = default;

void EditorApp::open_async(const fs::path& path) { loader_.start(path, render_.crease_degrees); }

void EditorApp::open_now(const fs::path& path) { adopt(editor::load_scene(path, render_.crease_degrees)); }

void EditorApp::adopt(editor::LoadedScene scene) {
  if (!scene.error.empty()) {
    message(scene.error, true);
    return;
  }
  shown_.reset();
  mesh_ = std::move(scene.mesh);
  base_check_shown_ = false;
  base_flagged_.clear();
  if (scene.crease)  // made on the loader's thread; a crease angle changed since is applied next frame
    renderer_->set_mesh(mesh_->geometry, std::move(*scene.crease));
  else
    renderer_->set_mesh(mesh_->geometry, render_.crease_degrees);
  doc_.reset(std::move(scene.project), scene.project_file, scene.unsaved);
  live_.clear();
  panel_.offset_range.clear();
  tool_.reset();
  editor::frame_box(camera_, mesh_->geometry.bbox);
  camera_.yaw = 0.5;
  camera_.pitch = 0.3;
  // A project opens looking at its text: from the side where its curve points are.
  Vec3 sum(0.0);
  int n = 0;
  for (const auto& it : doc_.project().items)
    for (const auto& c : it.curve) sum += c.position, ++n;
  if (n > 0) {
    Vec3 dir = sum / double(n) - camera_.target;
    if (glm::length(dir) > 1e-9 * camera_.scene_radius) {
      dir = glm::normalize(dir);
      camera_.pitch = std::asin(std::clamp(dir.y, -0.99, 0.99));
      camera_.yaw = std::atan2(dir.x, dir.z);
    }
  }
  if (!interactive_) toggles_.outlines = false;  // --screenshot shows the result
  if (interactive_) {
    recent_.push(scene.project_file ? *scene.project_file : fs::path(mesh_->file));
    const auto& lr = mesh_->load;
    message("opened " + fs::path(mesh_->file).filename().string() + ": " +
            std::to_string(mesh_->mesh.n_faces()) + " faces, " +
            std::to_string(static_cast<int>(mesh_->load_ms)) + " ms" +
            (lr.warnings.empty() ? "" : " (" + std::to_string(lr.warnings.size()) + " load warnings)"));
  }
}

void EditorApp::show_base_check(bool wait) {
  if (!mesh_ || base_check_shown_ || !mesh_->base_check) return;
  if (!wait && !mesh_->base_check->ready()) return;
  base_check_shown_ = true;
  const auto& pairs = mesh_->base_check->result().intersecting;
  if (pairs.empty()) return;
  std::vector<int>& faces = base_flagged_;
  for (const auto& [a, b] : pairs) faces.insert(faces.end(), {a, b});
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  renderer_->set_flagged_faces(faces, mesh_->geometry);
  if (interactive_)
    message(describe_base_intersections(mesh_->mesh, mesh_->file, pairs) +
                " (in red): what is built on it is not a valid solid either; repair the mesh first",
            true);
}

void EditorApp::update_previews() {
  if (!mesh_) return;
  const auto& items = doc_.project().items;
  panel_.offset_range.resize(items.size(), 0.0);
  // Dirty propagation: only the stages an edit touched re-run (live_preview.h).
  frame_record_.previews += live_.update(*mesh_, items);
}

void EditorApp::request_build() {
  const double mm = 1.0 / millimetres_per_unit(doc_.project().unit);  // mesh units
  shown_.set_print_checks(panel_.check_printing ? panel_.min_feature_mm * mm : 0.0,
                          panel_.check_printing ? panel_.min_height_mm * mm : 0.0,
                          " " + unit_symbol(doc_.project().unit));
  if (shown_.request(mesh_, doc_.revision(), doc_.project().items, previews_) ==
      editor::ShownBuild::Change::Cleared)
    renderer_->clear_patch();
}

void EditorApp::take_build() {
  switch (shown_.take(!interactive_)) {
    case editor::ShownBuild::Change::Failed: renderer_->clear_patch(); break;
    case editor::ShownBuild::Change::Result:
      renderer_->set_patch(shown_.result().patch, mesh_->geometry);
      break;
    default: break;
  }
}

// View > Crease angle: the base's normals are remade and the patch shaded again.
void EditorApp::apply_crease_angle() {
  if (!mesh_ || static_cast<double>(render_.crease_degrees) == renderer_->crease_degrees()) return;
  renderer_->set_mesh(mesh_->geometry, render_.crease_degrees);
  if (!base_flagged_.empty()) renderer_->set_flagged_faces(base_flagged_, mesh_->geometry);
  if (shown_.have_result()) renderer_->set_patch(shown_.result().patch, mesh_->geometry);
}

void EditorApp::settle() {
  show_base_check(true);
  update_previews();
  request_build();
  take_build();
  take_export();
  build_overlay();
}

void EditorApp::build_overlay() {
  overlay_.clear();
  if (!mesh_) return;
  editor::OverlayView view;
  view.curve = toggles_.curve;
  view.outlines = toggles_.outlines;
  view.control_points = toggles_.control_points;
  view.boxes = toggles_.boxes;
  view.point_markers = interactive_;
  view.selected_item = tool_.selected_item;
  view.selected_point = tool_.selected_point;
  view.hover_point = tool_.hover_point;
  if (tool_.hover) view.hover = tool_.hover->position;
  editor::build_overlay_lines(mesh_->geometry, doc_.project().items, previews_, view,
                              overlay_lines_);
  auto copy = [](const std::vector<editor::OverlayVertex>& from, std::vector<Overlay::Vertex>& to) {
    to.resize(from.size());
    for (size_t i = 0; i < from.size(); ++i) to[i] = {from[i].p, from[i].c};
  };
  copy(overlay_lines_.lines, overlay_.lines);
  copy(overlay_lines_.small_points, overlay_.small_points);
  copy(overlay_lines_.large_points, overlay_.large_points);
  // Printability findings, where they are on the model.
  if (shown_.have_result())
    for (const ItemReport& item : shown_.result().report.items)
      for (const PrintFinding& f : item.printability)
        if (f.glyph >= 0) overlay_.large_points.push_back({glm::vec3(f.where), glm::vec4(1, 0.2f, 1, 1)});
}

void EditorApp::handle_mouse() {
  ImGuiIO& io = ImGui::GetIO();
  editor::MouseFrame m;
  glfwGetCursorPos(window_, &m.x, &m.y);
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  m.over_ui = io.WantCaptureMouse;
  auto imgui_index = [](editor::MouseButton b) {
    return b == editor::MouseButton::Left ? 0 : b == editor::MouseButton::Right ? 1 : 2;
  };
  for (auto b : {editor::MouseButton::Left, editor::MouseButton::Right, editor::MouseButton::Middle})
    if (ImGui::IsMouseClicked(imgui_index(b))) {
      m.pressed = b;
      break;
    }
  // The held button's release (or the one just pressed, for a click within one frame).
  if (auto held = tool_.held() ? tool_.held() : m.pressed)
    if (ImGui::IsMouseReleased(imgui_index(*held))) m.released = held;
  m.ctrl = io.KeyCtrl;
  m.wheel = io.MouseWheel;
  editor::CurveToolScene scene{doc_, camera_, mesh_.get(), previews_, double(w), double(h)};
  tool_.update(scene, m);
}

bool EditorApp::key_pressed(int key, int mods) const {
  const int relevant = GLFW_MOD_CONTROL | GLFW_MOD_SHIFT | GLFW_MOD_ALT;
  for (const KeyPress& k : keys_)
    if (k.key == key && (k.mods & relevant) == mods) return true;
  return false;
}

void EditorApp::handle_keys() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;
  const int C = GLFW_MOD_CONTROL, S = GLFW_MOD_SHIFT;
  if (key_pressed(GLFW_KEY_Z, C)) doc_.undo();
  if (key_pressed(GLFW_KEY_Z, C | S) || key_pressed(GLFW_KEY_Y, C)) doc_.redo();
  if (key_pressed(GLFW_KEY_Q, C)) request_quit();
  if (key_pressed(GLFW_KEY_O, C)) open_open();
  if (key_pressed(GLFW_KEY_S, C) && doc_.file()) {
    save_to(*doc_.file());
  } else if (key_pressed(GLFW_KEY_S, C) || key_pressed(GLFW_KEY_S, C | S)) {
    open_save_as();
  }
  if (key_pressed(GLFW_KEY_E, C) && mesh_) open_export(false);
  if (key_pressed(GLFW_KEY_F) && mesh_) editor::frame_box(camera_, mesh_->geometry.bbox);
  if (key_pressed(GLFW_KEY_1)) editor::set_standard_view(camera_, editor::StandardView::Front);
  if (key_pressed(GLFW_KEY_2)) editor::set_standard_view(camera_, editor::StandardView::Back);
  if (key_pressed(GLFW_KEY_3)) editor::set_standard_view(camera_, editor::StandardView::Left);
  if (key_pressed(GLFW_KEY_4)) editor::set_standard_view(camera_, editor::StandardView::Right);
  if (key_pressed(GLFW_KEY_6)) editor::set_standard_view(camera_, editor::StandardView::Top);
  if (key_pressed(GLFW_KEY_6, S)) editor::set_standard_view(camera_, editor::StandardView::Bottom);
  if (key_pressed(GLFW_KEY_5)) camera_.ortho = !camera_.ortho;
  if (key_pressed(GLFW_KEY_W)) render_.wireframe = !render_.wireframe;
  if (key_pressed(GLFW_KEY_DELETE) || key_pressed(GLFW_KEY_BACKSPACE)) tool_.delete_selected_point(doc_);
  if (key_pressed(GLFW_KEY_C) && tool_.selected_item < doc_.project().items.size())
    editor::set_closed(doc_, tool_.selected_item, !doc_.project().items[tool_.selected_item].closed);
  if (key_pressed(GLFW_KEY_ESCAPE)) tool_.selected_point = -1;
  if (key_pressed(GLFW_KEY_F1)) show_help_ = !show_help_;
  if (key_pressed(GLFW_KEY_F12)) ui_screenshot_ = true;
}

void EditorApp::request_quit() {
  if (doc_.dirty() && !quit_confirmed_) {
    ask_quit_ = true;
  } else {
    quit_now_ = true;
  }
}

void EditorApp::shutdown() {
  if (autosave_) {
    try {
      autosave_->on_exit(doc_);
    } catch (const InputError& e) {
      std::fprintf(stderr, "geotext: %s\n", e.what());
    }
  }
}

void EditorApp::on_drop(const std::vector<std::string>& paths) {
  if (!paths.empty()) request_open(paths.front());
}

void EditorApp::frame() {
  // Phases for the frame log (frame_log.h): update, ui, draw, swap.
  frame_record_ = {};
  editor::PhaseTimer timer;
  timer.start();
  glfwPollEvents();
  if (glfwWindowShouldClose(window_)) {
    glfwSetWindowShouldClose(window_, GLFW_FALSE);
    request_quit();
  }
  if (auto scene = loader_.take()) adopt(std::move(*scene));
  timer.lap(frame_record_.update);

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  draw_ui();
  timer.lap(frame_record_.ui);
  if (!browser_.is_open() && !ask_quit_ && !ask_open_ && !recovery_offer_ && !exporter_.question()) {
    handle_mouse();
    handle_keys();
  }
  show_base_check(false);
  const double cpu0 = editor::thread_cpu_ms();
  update_previews();
  const double cpu1 = editor::thread_cpu_ms();
  request_build();
  take_build();
  take_export();
  apply_crease_angle();
  frame_record_.preview_cpu_ms = cpu1 - cpu0;
  frame_record_.patch_cpu_ms = editor::thread_cpu_ms() - cpu1;
  build_overlay();
  timer.lap(frame_record_.update);
  ImGui::Render();
  timer.lap(frame_record_.ui);

  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  renderer_->draw(camera_, fw, fh, render_, overlay_);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (ui_screenshot_) screenshot_ui();
  timer.lap(frame_record_.draw);
  glfwSwapBuffers(window_);
  timer.lap(frame_record_.swap);
  keys_.clear();

  if (autosave_) {
    double now = std::chrono::duration<double>(
                     std::chrono::steady_clock::now().time_since_epoch()).count();
    try {
      if (!doc_.in_gesture()) autosave_->tick(now, doc_);
    } catch (const InputError& e) {
      message(std::string("autosave failed: ") + e.what(), true);
    }
  }
  if (frame_log_) {
    timer.lap(frame_record_.update);
    frame_record_.dragging = tool_.dragging_point();
    frame_record_.loading = loader_.loading();
    frame_record_.overlay_vertices =
        overlay_.lines.size() + overlay_.small_points.size() + overlay_.large_points.size();
    frame_log_->write(frame_record_);
  }
}

}  // namespace geotext::gui

namespace geotext::gui {

void EditorApp::offer_recovery() {
  if (!autosave_) return;
  try {
    auto r = editor::read_recovery(autosave_->path());
    if (r && !r->clean_exit) recovery_offer_ = std::move(r);
  } catch (const InputError& e) {
    message(std::string("the recovery file could not be read: ") + e.what(), true);
  }
}

}  // namespace geotext::gui
