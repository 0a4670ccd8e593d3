// The interactive editor: owns the document, the view state and the GPU buffers, and calls
// core for everything geometric: it runs the pipeline and draws what the pipeline returns
// (docs/ARCHITECTURE.md, "The editor's threads").
// editor_app.cpp: loading, the frame loop, overlay, keys (the mouse is the curve tool's,
// editor/app/curve_tool.h); editor_panels.cpp: menu, help and modal windows (the Text panel
// and the status bar are functions over this state, text_panel.h); editor_files.cpp: open /
// save / export / screenshots / recent files. The build on screen and exports are
// editor/app's ShownBuild and Exporter.
#pragma once

#include <chrono>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/font/font.h"
#include "core/project/pipeline.h"
#include "editor/app/autosave.h"
#include "editor/app/shown_build.h"
#include "editor/app/camera.h"
#include "editor/app/curve_tool.h"
#include "editor/app/document.h"
#include "editor/app/exporter.h"
#include "editor/app/frame_log.h"
#include "editor/app/live_preview.h"
#include "editor/app/preview_overlay.h"
#include "editor/app/scene_files.h"
#include "editor/gui/file_browser.h"
#include "editor/gui/scene_renderer.h"
#include "editor/gui/text_panel.h"

struct GLFWwindow;

namespace geotext::gui {

class EditorApp {
 public:
  // `interactive` false: the --screenshot run (no autosave, no dialogs).
  EditorApp(GLFWwindow* window, bool interactive);
  ~EditorApp();

  // Opening: a mesh (new project with one text item) or a project file.
  void open_async(const std::filesystem::path& path);
  void open_now(const std::filesystem::path& path);  // blocking; throws InputError
  // What the File menu, recent files and drops call: with unsaved changes it asks first
  // (opening replaces the document, and the next autosave would replace its recovery).
  void request_open(const std::filesystem::path& path);
  void adopt(editor::LoadedScene scene);             // install a loaded scene

  void frame();              // one interactive frame: update, UI, input, draw, swap
  bool wants_quit() const { return quit_now_; }
  void request_quit();       // asks first when there is unsaved work
  void shutdown();           // final autosave

  // --screenshot: bring previews and the build up to date, then draw the scene alone.
  void settle();
  void write_scene_png(const std::filesystem::path& out, int width, int height);

  void on_drop(const std::vector<std::string>& paths);
  // View > Crease angle (scene_renderer.h RenderSettings), before a mesh opens: --crease.
  void set_crease_degrees(float degrees) { render_.crease_degrees = degrees; }
  // Key presses straight from GLFW: a press and release inside one frame (fast typing,
  // xdotool) would be missed by polling key state.
  void on_key(int key, int mods) { keys_.push_back({key, mods}); }
  void offer_recovery();     // at start: a crash left a recovery file

 private:
  // editor_app.cpp
  void update_previews();
  // Once the base's own check (core/project/base_check.h) is done: its intersecting faces in
  // red and a message; `wait`: block for it (a screenshot).
  void show_base_check(bool wait);
  void request_build();
  void take_build();
  void apply_crease_angle();
  void build_overlay();
  void handle_mouse();
  void handle_keys();
  // editor_panels.cpp
  void draw_ui();
  void draw_menu();
  void draw_help();
  void draw_modals();
  enum class UnsavedChoice { None, Save, Discard, Cancel };
  UnsavedChoice unsaved_changes_buttons();
  void open_save_as();  // the file browser for Save project as
  void open_open();                  // the file browser for Open
  void open_export(bool text_only);  // the file browser for Export / Export text only
  std::filesystem::path save_folder() const;  // where Save and Export start
  // editor_files.cpp
  void save_to(const std::filesystem::path& path);
  // Starts an export (exporter_); an invalid solid waits there for the user's answer.
  void export_to(const std::filesystem::path& path, bool text_only);
  void take_export();  // reports what the exporter wrote, or its question
  void screenshot_ui();
  void handle_browser_result(const std::filesystem::path& p);
  void message(const std::string& text, bool error = false);

  GLFWwindow* window_;
  bool interactive_;
  std::unique_ptr<SceneRenderer> renderer_;
  editor::EditorDocument doc_;
  std::shared_ptr<const PipelineMesh> mesh_;
  bool base_check_shown_ = false;  // show_base_check ran for mesh_
  std::vector<int> base_flagged_;  // ... and the base faces it drew in red
  editor::SceneLoader loader_;  // File > Open off the UI thread

  editor::Camera camera_;
  RenderSettings render_;
  ViewToggles toggles_;
  Overlay overlay_;
  editor::CurveTool tool_;  // clicks, drags and the selection

  editor::LivePreview live_;  // the layout previews, with the UI thread's own fonts
  const std::vector<editor::ItemPreview>& previews_{live_.previews()};
  editor::OverlayLines overlay_lines_;  // built GL-free, copied into overlay_
  std::unique_ptr<editor::FrameLog> frame_log_;  // GEOTEXT_FRAME_LOG
  editor::FrameRecord frame_record_;
  editor::ShownBuild shown_;  // the worker's build of the document, drawn over the base
  editor::Exporter exporter_;  // File > Export, on its own worker

  std::unique_ptr<editor::Autosaver> autosave_;
  editor::RecentFiles recent_;
  TextPanelState panel_;  // the Text panel's own state (text_panel.h)

  FileBrowser browser_;
  enum class BrowserPurpose { None, Open, SaveAs, Export, ExportTextOnly, Screenshot, FontFile, LogoFile };
  BrowserPurpose browser_purpose_ = BrowserPurpose::None;
  std::optional<std::filesystem::path> last_folder_;  // of the last file chosen in the browser
  bool quit_after_save_ = false;
  std::optional<std::filesystem::path> open_after_save_;  // save-as, then open this
  std::optional<std::filesystem::path> ask_open_;          // "unsaved changes" before opening

  bool show_help_ = false, ask_quit_ = false, quit_now_ = false, quit_confirmed_ = false;
  std::optional<editor::Recovery> recovery_offer_;
  std::string status_;
  bool status_error_ = false;
  struct KeyPress {
    int key, mods;
  };
  std::vector<KeyPress> keys_;  // this frame's presses
  bool key_pressed(int key, int mods = 0) const;  // mods: GLFW_MOD_* that must be held
  bool ui_screenshot_ = false;
  int ui_screenshot_count_ = 0;
};

}  // namespace geotext::gui
