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
#include "editor/app/commands.h"

namespace geotext::gui {
namespace fs = std::filesystem;
using editor::EditorDocument;

namespace {

constexpr double kDragThresholdPx = 4.0;  // a press that moves less is a click
constexpr double kPointRadiusPx = 9.0;    // a click this close to a curve point grabs it

bool is_project_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext == ".json";
}

LoadedScene load_scene(const fs::path& path) {
  LoadedScene s;
  if (is_project_file(path)) {
    s.project = load_project(path);
    s.project_file = fs::absolute(path);
    s.mesh = load_pipeline_mesh(s.project.mesh);
  } else {
    s.mesh = load_pipeline_mesh(path);
    s.project.mesh = fs::absolute(path);
    s.project.items.push_back(editor::default_item(s.mesh->geometry.bbox.diagonal()));
  }
  return s;
}

}  // namespace

EditorApp::EditorApp(GLFWwindow* window, bool interactive)
    : window_(window), interactive_(interactive) {
  renderer_ = std::make_unique<SceneRenderer>();
  if (interactive_) {
    autosave_ = std::make_unique<editor::Autosaver>(editor::default_recovery_path(), 3.0);
    load_recent();
    frame_log_ = editor::FrameLog::from_env();
  }
}

EditorApp::~EditorApp() = default;

void EditorApp::open_async(const fs::path& path) {
  if (loading_.valid()) return;
  loading_path_ = path.string();
  loading_since_ = std::chrono::steady_clock::now();
  loading_ = std::async(std::launch::async, [path] {
    try {
      return load_scene(path);
    } catch (const InputError& e) {
      LoadedScene s;
      s.error = e.what();
      return s;
    } catch (const std::exception& e) {
      LoadedScene s;
      s.error = std::string("internal error: ") + e.what();
      return s;
    }
  });
}

void EditorApp::open_now(const fs::path& path) { adopt(load_scene(path)); }

void EditorApp::adopt(LoadedScene scene) {
  if (!scene.error.empty()) {
    message(scene.error, true);
    return;
  }
  job_.cancel();
  mesh_ = std::move(scene.mesh);
  renderer_->set_mesh(mesh_->geometry);
  doc_.reset(std::move(scene.project), scene.project_file, scene.unsaved);
  live_.clear();
  offset_range_.clear();
  have_result_ = false;
  build_error_.clear();
  requested_revision_ = ~uint64_t(0);
  selected_item_ = 0;
  selected_point_ = -1;
  hover_.reset();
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
    push_recent(scene.project_file ? *scene.project_file : fs::path(mesh_->file));
    const auto& lr = mesh_->load;
    message("opened " + fs::path(mesh_->file).filename().string() + ": " +
            std::to_string(mesh_->mesh.n_faces()) + " faces, " +
            std::to_string(static_cast<int>(mesh_->load_ms)) + " ms" +
            (lr.warnings.empty() ? "" : " (" + std::to_string(lr.warnings.size()) + " load warnings)"));
  }
}

void EditorApp::update_previews() {
  if (!mesh_) return;
  const auto& items = doc_.project().items;
  offset_range_.resize(items.size(), 0.0);
  // Dirty propagation: only the stages an edit touched re-run (live_preview.h).
  frame_record_.previews += live_.update(*mesh_, items);
}

void EditorApp::request_build() {
  if (!mesh_ || doc_.revision() == requested_revision_) return;
  requested_revision_ = doc_.revision();
  editor::BuildRequest req;
  req.mesh = mesh_;
  requested_items_.clear();
  req.items = editor::buildable_items(doc_.project().items, previews_, &requested_items_, &req.fronts);
  req.options.build_output = false;  // the editor draws base + patch
  req.options.check_output = false;
  req.revision = doc_.revision();
  if (req.items.empty()) {
    job_.cancel();
    renderer_->clear_patch();
    have_result_ = false;
    build_error_.clear();
    return;
  }
  patch_stale_ = true;
  job_.request(std::move(req));
}

void EditorApp::take_build() {
  auto out = interactive_ ? job_.take() : job_.wait();
  if (!out) return;
  patch_stale_ = false;
  build_wall_ms_ = out->wall_ms;
  if (!out->ok) {
    if (export_after_build_) message("not exported: " + out->error, true);
    export_after_build_.reset();
    build_error_ = out->error;
    have_result_ = false;
    renderer_->clear_patch();
    return;
  }
  build_error_.clear();
  built_ = std::move(out->result);
  result_items_ = requested_items_;  // take() only delivers the newest request
  have_result_ = true;
  renderer_->set_patch(built_.patch, mesh_->geometry);
  if (export_after_build_) {
    const auto path = *export_after_build_;
    export_after_build_.reset();
    export_to(path, false);
  }
}

void EditorApp::settle() {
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
  view.selected_item = selected_item_;
  view.selected_point = selected_point_;
  view.hover_point = hover_point_;
  if (hover_) view.hover = hover_->position;
  editor::build_overlay_lines(mesh_->geometry, doc_.project().items, previews_, view,
                              overlay_lines_);
  auto copy = [](const std::vector<editor::OverlayVertex>& from, std::vector<Overlay::Vertex>& to) {
    to.resize(from.size());
    for (size_t i = 0; i < from.size(); ++i) to[i] = {from[i].p, from[i].c};
  };
  copy(overlay_lines_.lines, overlay_.lines);
  copy(overlay_lines_.small_points, overlay_.small_points);
  copy(overlay_lines_.large_points, overlay_.large_points);
}

std::optional<PickHit> EditorApp::pick_at(double x, double y) const {
  if (!mesh_) return std::nullopt;
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  editor::Ray r = editor::cursor_ray(camera_, x, y, w, h);
  return mesh_->query.pick(r.origin, r.dir);
}

int EditorApp::point_under_cursor(double x, double y, size_t* item) const {
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  const auto& items = doc_.project().items;
  double best = kPointRadiusPx;
  int found = -1;
  // The selected item first, so its points win over overlapping ones.
  std::vector<size_t> order;
  if (selected_item_ < items.size()) order.push_back(selected_item_);
  for (size_t i = 0; i < items.size(); ++i)
    if (i != selected_item_) order.push_back(i);
  for (size_t i : order) {
    for (size_t k = 0; k < items[i].curve.size(); ++k) {
      Vec3 s = editor::project_to_screen(camera_, items[i].curve[k].position, w, h);
      if (s.z < -1 || s.z > 1) continue;
      double d = std::hypot(s.x - x, s.y - y);
      if (d < best) {
        best = d;
        found = static_cast<int>(k);
        if (item) *item = i;
      }
    }
    if (found >= 0) return found;
  }
  return -1;
}

int EditorApp::insert_index(size_t item, const Vec3& at) const {
  const auto& curve = doc_.project().items[item].curve;
  if (item >= previews_.size() || !previews_[item]->curve) return static_cast<int>(curve.size());
  const PlacementCurve& c = previews_[item]->curve->curve;
  size_t best = 0;
  double best_d = 1e300;
  for (size_t i = 0; i < c.positions.size(); ++i) {
    double d = glm::length(c.positions[i] - at);
    if (d < best_d) best_d = d, best = i;
  }
  // The span whose knots enclose the nearest sample; the new point goes between them.
  for (size_t k = 0; k + 1 < c.knots.size(); ++k)
    if (static_cast<int>(best) >= c.knots[k] && static_cast<int>(best) < c.knots[k + 1])
      return static_cast<int>(k + 1);
  return static_cast<int>(curve.size());
}

size_t EditorApp::ensure_item() {
  if (doc_.project().items.empty()) {
    editor::add_item(doc_, editor::default_item(mesh_ ? mesh_->geometry.bbox.diagonal() : 1.0));
    selected_item_ = 0;
  }
  selected_item_ = std::min(selected_item_, doc_.project().items.size() - 1);
  return selected_item_;
}

void EditorApp::delete_selected_point() {
  const auto& items = doc_.project().items;
  if (selected_item_ >= items.size() || selected_point_ < 0 ||
      selected_point_ >= static_cast<int>(items[selected_item_].curve.size()))
    return;
  editor::delete_point(doc_, selected_item_, static_cast<size_t>(selected_point_));
  selected_point_ = std::min(selected_point_,
                             static_cast<int>(doc_.project().items[selected_item_].curve.size()) - 1);
}

void EditorApp::handle_mouse() {
  ImGuiIO& io = ImGui::GetIO();
  double x = 0, y = 0;
  glfwGetCursorPos(window_, &x, &y);
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  const bool over_ui = io.WantCaptureMouse && press_button_ < 0;
  const double dx = x - last_x_, dy = y - last_y_;

  if (!over_ui && !(drag_point_ && dragged_)) {
    hover_ = pick_at(x, y);
    size_t it = 0;
    hover_point_ = point_under_cursor(x, y, &it);
    if (hover_point_ >= 0 && it != selected_item_) hover_point_ = -1;
  } else if (over_ui) {
    hover_.reset();
    hover_point_ = -1;
  }

  if (press_button_ < 0 && !over_ui) {
    for (int b : {GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_RIGHT, GLFW_MOUSE_BUTTON_MIDDLE})
      if (ImGui::IsMouseClicked(b == GLFW_MOUSE_BUTTON_LEFT ? 0 : b == GLFW_MOUSE_BUTTON_RIGHT ? 1 : 2)) {
        press_button_ = b;
        press_x_ = x, press_y_ = y;
        dragged_ = false;
        drag_point_ = false;
        if (b == GLFW_MOUSE_BUTTON_LEFT) {
          size_t it = 0;
          int k = point_under_cursor(x, y, &it);
          if (k >= 0) {
            selected_item_ = it;
            selected_point_ = k;
            drag_point_ = true;
          }
        }
        break;
      }
  }

  if (press_button_ >= 0) {
    const int imgui_button = press_button_ == GLFW_MOUSE_BUTTON_LEFT    ? 0
                             : press_button_ == GLFW_MOUSE_BUTTON_RIGHT ? 1
                                                                        : 2;
    if (!dragged_ && std::hypot(x - press_x_, y - press_y_) > kDragThresholdPx) {
      dragged_ = true;
      if (drag_point_) doc_.begin_gesture("move curve point");
    }
    if (dragged_ && (dx != 0 || dy != 0)) {
      if (press_button_ == GLFW_MOUSE_BUTTON_LEFT && drag_point_) {
        // The point slides over the surface: re-pick under the cursor every move.
        if (auto hit = pick_at(x, y)) {
          editor::move_point(doc_, selected_item_, static_cast<size_t>(selected_point_),
                             editor::curve_point(hit->point, hit->position));
          hover_ = hit;
        }
      } else if (press_button_ == GLFW_MOUSE_BUTTON_LEFT) {
        editor::orbit(camera_, dx, dy);
      } else {
        editor::pan(camera_, dx, dy, h);
      }
    }
    if (ImGui::IsMouseReleased(imgui_button)) {
      if (!dragged_) {
        if (press_button_ == GLFW_MOUSE_BUTTON_LEFT && !drag_point_) {
          if (auto hit = pick_at(x, y)) {
            size_t item = ensure_item();
            auto cp = editor::curve_point(hit->point, hit->position);
            if (io.KeyCtrl && doc_.project().items[item].curve.size() >= 2) {
              int at = insert_index(item, hit->position);
              editor::insert_point(doc_, item, static_cast<size_t>(at), cp);
              selected_point_ = at;
            } else {
              editor::append_point(doc_, item, cp);
              selected_point_ = static_cast<int>(doc_.project().items[item].curve.size()) - 1;
            }
          } else {
            selected_point_ = -1;
          }
        } else if (press_button_ == GLFW_MOUSE_BUTTON_RIGHT) {
          size_t it = 0;
          int k = point_under_cursor(x, y, &it);
          if (k >= 0) {
            selected_item_ = it;
            selected_point_ = k;
            delete_selected_point();
          }
        }
      }
      if (drag_point_ && dragged_) doc_.end_gesture();
      press_button_ = -1;
      dragged_ = drag_point_ = false;
    }
  }

  if (!over_ui && io.MouseWheel != 0.0f) {
    editor::Ray r = editor::cursor_ray(camera_, x, y, w, h);
    Vec3 toward = hover_ ? hover_->position
                         : r.origin + r.dir * glm::dot(camera_.target - r.origin, r.dir);
    editor::zoom_toward(camera_, std::pow(0.85, io.MouseWheel), toward);
  }
  last_x_ = x, last_y_ = y;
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
  if (key_pressed(GLFW_KEY_O, C)) {
    browser_purpose_ = BrowserPurpose::Open;
    browser_.open("Open mesh or project", false,
                  {{"Meshes and projects", {".obj", ".ply", ".stl", ".off", ".gltf", ".glb", ".json"}},
                   {"All files", {}}},
                  doc_.project().mesh);
  }
  if (key_pressed(GLFW_KEY_S, C) && doc_.file()) {
    save_to(*doc_.file());
  } else if (key_pressed(GLFW_KEY_S, C) || key_pressed(GLFW_KEY_S, C | S)) {
    open_save_as();
  }
  if (key_pressed(GLFW_KEY_E, C)) {
    browser_purpose_ = BrowserPurpose::Export;
    browser_.open("Export mesh", true,
                  {{"glTF binary", {".glb"}}, {"glTF", {".gltf"}}, {"OBJ", {".obj"}},
                   {"PLY", {".ply"}}, {"STL", {".stl"}}, {"OFF", {".off"}}},
                  doc_.project().mesh, "geotext.glb");
  }
  if (key_pressed(GLFW_KEY_F) && mesh_) editor::frame_box(camera_, mesh_->geometry.bbox);
  if (key_pressed(GLFW_KEY_1)) editor::set_standard_view(camera_, editor::StandardView::Front);
  if (key_pressed(GLFW_KEY_2)) editor::set_standard_view(camera_, editor::StandardView::Back);
  if (key_pressed(GLFW_KEY_3)) editor::set_standard_view(camera_, editor::StandardView::Left);
  if (key_pressed(GLFW_KEY_4)) editor::set_standard_view(camera_, editor::StandardView::Right);
  if (key_pressed(GLFW_KEY_6)) editor::set_standard_view(camera_, editor::StandardView::Top);
  if (key_pressed(GLFW_KEY_6, S)) editor::set_standard_view(camera_, editor::StandardView::Bottom);
  if (key_pressed(GLFW_KEY_5)) camera_.ortho = !camera_.ortho;
  if (key_pressed(GLFW_KEY_W)) render_.wireframe = !render_.wireframe;
  if (key_pressed(GLFW_KEY_DELETE) || key_pressed(GLFW_KEY_BACKSPACE)) delete_selected_point();
  if (key_pressed(GLFW_KEY_C) && selected_item_ < doc_.project().items.size())
    editor::set_closed(doc_, selected_item_, !doc_.project().items[selected_item_].closed);
  if (key_pressed(GLFW_KEY_ESCAPE)) selected_point_ = -1;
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
  if (loading_.valid() &&
      loading_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
    adopt(loading_.get());
  timer.lap(frame_record_.update);

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  draw_ui();
  timer.lap(frame_record_.ui);
  if (!browser_.is_open() && !ask_quit_ && !ask_open_ && !recovery_offer_ && !pending_export_) {
    handle_mouse();
    handle_keys();
  }
  const double cpu0 = editor::thread_cpu_ms();
  update_previews();
  const double cpu1 = editor::thread_cpu_ms();
  request_build();
  take_build();
  take_export();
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
    frame_record_.dragging = drag_point_ && dragged_;
    frame_record_.loading = loading_.valid();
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
