// The editor's ImGui windows: menu bar, help, modal prompts (the text panel and the status bar
// are editor/gui/text_panel.h).
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/base/errors.h"
#include "core/layout/layout_text.h"
#include "editor/app/commands.h"
#include "editor/gui/editor_app.h"

namespace geotext::gui {
namespace fs = std::filesystem;

namespace {

const char* kShortcuts[][2] = {
    {"Left click on the model", "append a curve point to the selected text item"},
    {"Ctrl + left click", "insert a point into the curve where you click"},
    {"Left drag on a point", "slide it over the surface (one undo step)"},
    {"Right click on a point", "delete it (also Del / Backspace for the selected point)"},
    {"Left drag", "orbit"},
    {"Right or middle drag", "pan"},
    {"Mouse wheel", "zoom toward the cursor"},
    {"F", "frame the model"},
    {"1 / 2 / 3 / 4", "front / back / left / right view"},
    {"6 / Shift+6", "top / bottom view"},
    {"5", "toggle orthographic / perspective"},
    {"W", "toggle wireframe"},
    {"C", "toggle closed curve"},
    {"Esc", "deselect the point"},
    {"Ctrl+Z", "undo"},
    {"Ctrl+Y, Ctrl+Shift+Z", "redo"},
    {"Ctrl+O", "open a mesh or project"},
    {"Ctrl+S / Ctrl+Shift+S", "save / save as project"},
    {"Ctrl+E", "export the result (GLB by default)"},
    {"Ctrl+Q", "quit (asks when there are unsaved changes)"},
    {"F1", "this help"},
    {"F12", "screenshot of the window (geotext-screenshot-N.png)"},
};

}  // namespace

void EditorApp::draw_ui() {
  draw_menu();
  const PanelRequest request =
      draw_text_panel(panel_, {doc_, tool_, mesh_.get(), previews_, shown_, toggles_, render_});
  if (request == PanelRequest::FontFile) {
    browser_purpose_ = BrowserPurpose::FontFile;
    browser_.open("Open font file", false,
                  {{"Fonts", {".ttf", ".otf", ".ttc", ".otc"}}, {"All files", {}}},
                  "/usr/share/fonts");
  } else if (request == PanelRequest::LogoFile) {
    browser_purpose_ = BrowserPurpose::LogoFile;
    browser_.open("Open logo", false, {{"SVG logos", {".svg"}}, {"All files", {}}}, save_folder());
  }
  draw_status_bar({doc_, camera_, previews_, shown_, status_, status_error_, mesh_.get()});
  if (show_help_) draw_help();
  draw_modals();
  if (auto chosen = browser_.draw()) handle_browser_result(*chosen);
}

void EditorApp::draw_menu() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) open_open();
    if (ImGui::BeginMenu("Open recent", !recent_.list().empty())) {
      for (const auto& r : recent_.list())
        if (ImGui::MenuItem(r.string().c_str())) request_open(r);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Recover last session", nullptr, false,
                        autosave_ && fs::exists(autosave_->path()))) {
      try {
        recovery_offer_ = editor::read_recovery(autosave_->path());
      } catch (const InputError& e) {
        message(e.what(), true);
      }
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save project", "Ctrl+S", false, mesh_ != nullptr)) {
      if (doc_.file()) {
        save_to(*doc_.file());
      } else {
        open_save_as();
      }
    }
    if (ImGui::MenuItem("Save project as...", "Ctrl+Shift+S", false, mesh_ != nullptr))
      open_save_as();
    ImGui::Separator();
    if (ImGui::MenuItem("Export...", "Ctrl+E", false, mesh_ != nullptr)) open_export(false);
    if (ImGui::MenuItem("Export text only...", nullptr, false, mesh_ != nullptr)) open_export(true);
    if (ImGui::MenuItem("Screenshot...", nullptr, false, mesh_ != nullptr)) {
      browser_purpose_ = BrowserPurpose::Screenshot;
      browser_.open("Save screenshot", true, {{"PNG", {".png"}}}, fs::current_path(),
                    "geotext.png");
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) request_quit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    std::string u = "Undo " + doc_.undo_label(), r = "Redo " + doc_.redo_label();
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, doc_.can_undo())) doc_.undo();
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Y", false, doc_.can_redo())) doc_.redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Add text item", nullptr, false, mesh_ != nullptr)) {
      editor::add_item(doc_, editor::default_item(mesh_->geometry.bbox.diagonal()));
      tool_.selected_item = doc_.project().items.size() - 1;
      tool_.selected_point = -1;
    }
    if (ImGui::MenuItem("Delete curve point", "Del", false, tool_.selected_point >= 0))
      tool_.delete_selected_point(doc_);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Frame model", "F") && mesh_) editor::frame_box(camera_, mesh_->geometry.bbox);
    ImGui::MenuItem("Orthographic", "5", &camera_.ortho);
    ImGui::MenuItem("Wireframe", "W", &render_.wireframe);
    ImGui::MenuItem("Flat shading", nullptr, &render_.flat);
    ImGui::SetNextItemWidth(120);
    ImGui::SliderFloat("Crease angle", &render_.crease_degrees, 0.0f, 180.0f, "%.0f deg");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Edges that bend more than this shade sharp (180: all smooth)");
    ImGui::Separator();
    ImGui::MenuItem("Curve", nullptr, &toggles_.curve);
    ImGui::MenuItem("Outlines", nullptr, &toggles_.outlines);
    ImGui::MenuItem("Mapped control points", nullptr, &toggles_.control_points);
    ImGui::MenuItem("Collision boxes (OBB)", nullptr, &toggles_.boxes);
    ImGui::MenuItem("Result", nullptr, &render_.show_result);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Shortcuts", "F1", &show_help_);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void EditorApp::draw_help() {
  ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_Appearing);
  if (ImGui::Begin("Help: shortcuts", &show_help_)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      for (const auto& k : kShortcuts) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(k[0]);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(k[1]);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

// The buttons of an "unsaved changes" prompt and their keys (S, N, Esc); closes the popup
// once one is chosen.
EditorApp::UnsavedChoice EditorApp::unsaved_changes_buttons() {
  UnsavedChoice choice = UnsavedChoice::None;
  if (ImGui::Button("Save (S)") || key_pressed(GLFW_KEY_S)) choice = UnsavedChoice::Save;
  ImGui::SameLine();
  if (ImGui::Button("Don't save (N)") || key_pressed(GLFW_KEY_N)) choice = UnsavedChoice::Discard;
  ImGui::SameLine();
  if (ImGui::Button("Cancel (Esc)") || key_pressed(GLFW_KEY_ESCAPE)) choice = UnsavedChoice::Cancel;
  if (choice != UnsavedChoice::None) ImGui::CloseCurrentPopup();
  return choice;
}

// The browser starts beside the project file, or beside the mesh for a new project.
void EditorApp::open_save_as() {
  browser_purpose_ = BrowserPurpose::SaveAs;
  browser_.open("Save project", true, {{"Projects", {".json"}}},
                doc_.file() ? doc_.file()->parent_path() : save_folder(),
                doc_.file() ? doc_.file()->filename().string() : "project.json");
}

// Open starts in the folder last used, else beside the mesh.
void EditorApp::open_open() {
  browser_purpose_ = BrowserPurpose::Open;
  browser_.open("Open mesh or project", false,
                {{"Meshes and projects", {".obj", ".ply", ".stl", ".off", ".gltf", ".glb", ".json"}},
                 {"Projects", {".json"}},
                 {"All files", {}}},
                last_folder_.value_or(doc_.project().mesh));
}

// The export formats: glTF first (viewers), 3MF for slicers (base and text as parts).
void EditorApp::open_export(bool text_only) {
  browser_purpose_ = text_only ? BrowserPurpose::ExportTextOnly : BrowserPurpose::Export;
  browser_.open(text_only ? "Export the text solid" : "Export mesh", true,
                {{"glTF binary", {".glb"}}, {"3MF (slicers)", {".3mf"}}, {"glTF", {".gltf"}},
                 {"OBJ", {".obj"}}, {"PLY", {".ply"}}, {"STL", {".stl"}}, {"OFF", {".off"}}},
                save_folder(), text_only ? "geotext-text.glb" : "geotext.glb");
}

// Where Save and Export start: the folder last used in the file browser, else the working
// folder; never silently the folder of the mesh, which for the bundled model is the
// installed assets folder.
fs::path EditorApp::save_folder() const {
  if (last_folder_) return *last_folder_;
  std::error_code ec;
  return fs::current_path(ec);
}

void EditorApp::draw_modals() {
  if (loader_.loading()) {
    ImGui::OpenPopup("Loading");
    if (ImGui::BeginPopupModal("Loading", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      double t = loader_.seconds();
      ImGui::Text("Loading %s", loader_.path().c_str());
      // The loader reports no fraction, so the bar sweeps while it works.
      ImGui::ProgressBar(static_cast<float>(std::fmod(t * 0.5, 1.0)), ImVec2(360, 0), "");
      ImGui::Text("%.1f s", t);
      ImGui::EndPopup();
    }
  }
  if (ask_quit_) ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("The project has unsaved changes. Save them before quitting?");
    ImGui::TextDisabled("(they stay in the recovery file either way)");
    switch (unsaved_changes_buttons()) {
      case UnsavedChoice::Save:
        ask_quit_ = false;
        if (doc_.file()) {
          save_to(*doc_.file());
          quit_now_ = !doc_.dirty();
        } else {
          quit_after_save_ = true;
          open_save_as();
        }
        break;
      case UnsavedChoice::Discard:
        ask_quit_ = false;
        quit_confirmed_ = quit_now_ = true;
        break;
      case UnsavedChoice::Cancel: ask_quit_ = false; break;
      case UnsavedChoice::None: break;
    }
    ImGui::EndPopup();
  }
  if (ask_open_) ImGui::OpenPopup("Open with unsaved changes");
  if (ImGui::BeginPopupModal("Open with unsaved changes", nullptr,
                             ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The project has unsaved changes. Save them before opening %s?",
                ask_open_ ? ask_open_->filename().string().c_str() : "");
    ImGui::TextDisabled("(Don't save discards them: the recovery file then follows the new file)");
    const fs::path target = ask_open_.value_or(fs::path());
    const UnsavedChoice choice = unsaved_changes_buttons();
    if (choice != UnsavedChoice::None) ask_open_.reset();
    if (choice == UnsavedChoice::Save) {
      if (doc_.file()) {
        save_to(*doc_.file());
        if (!doc_.dirty()) open_async(target);
      } else {
        open_after_save_ = target;
        open_save_as();
      }
    } else if (choice == UnsavedChoice::Discard) {
      open_async(target);
    }
    ImGui::EndPopup();
  }
  const editor::ExportPlan* question = exporter_.question();
  if (question) {
    ImGui::OpenPopup("Not a valid solid");
    // Anchored at its bottom edge, so the buttons stay in one place however long the reason.
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.5f + 80),
                            ImGuiCond_Always, ImVec2(0.5f, 1.0f));
  }
  if (ImGui::BeginPopupModal("Not a valid solid", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    // An auto-resized window has no width to wrap at, so the text sets one.
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 34);
    ImGui::TextWrapped("The result is not a valid solid: %s. Export anyway?",
                       question ? question->invalid_reason.c_str() : "");
    ImGui::PopTextWrapPos();
    ImGui::TextDisabled("(red faces in the view; the text panel offers the largest valid offset)");
    if (ImGui::Button("Export anyway")) {
      const editor::ExportEvent e = exporter_.answer(true);
      message(e.message, e.error);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || key_pressed(GLFW_KEY_ESCAPE)) {
      if (question) message(exporter_.answer(false).message);
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (recovery_offer_) ImGui::OpenPopup("Recover work");
  if (ImGui::BeginPopupModal("Recover work", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    size_t points = 0;
    for (const auto& it : recovery_offer_->project.items) points += it.curve.size();
    ImGui::Text("%s", recovery_offer_->clean_exit
                          ? "Unsaved work from the last session was kept."
                          : "GeoText did not close normally last time.");
    ImGui::Text("Recovery: %zu text items, %zu curve points on %s",
                recovery_offer_->project.items.size(), points,
                recovery_offer_->project.mesh.filename().string().c_str());
    if (ImGui::Button("Recover")) {
      editor::LoadedScene s;
      try {
        s.mesh = load_pipeline_mesh(recovery_offer_->project.mesh);
        s.project = recovery_offer_->project;
        if (!recovery_offer_->project_file.empty()) s.project_file = recovery_offer_->project_file;
        s.unsaved = true;
      } catch (const InputError& err) {
        s.error = err.what();
      }
      adopt(std::move(s));
      recovery_offer_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Not now")) {
      recovery_offer_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace geotext::gui
