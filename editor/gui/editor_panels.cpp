// The editor's ImGui windows: menu bar, text panel, status bar, help, modal prompts.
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

// Tracks one widget's edit session so a drag or a typing session is one undo step.
struct WidgetEdit {
  bool changed = false, activated = false, deactivated = false;
  void after_widget(bool c) {
    changed |= c;
    activated |= ImGui::IsItemActivated();
    deactivated |= ImGui::IsItemDeactivated();
  }
};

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
  draw_text_panel();
  draw_status_bar();
  if (show_help_) draw_help();
  draw_modals();
  if (auto chosen = browser_.draw()) handle_browser_result(*chosen);
}

void EditorApp::draw_menu() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) {
      browser_purpose_ = BrowserPurpose::Open;
      browser_.open("Open mesh or project", false,
                    {{"Meshes and projects", {".obj", ".ply", ".stl", ".off", ".gltf", ".glb", ".json"}},
                     {"Projects", {".json"}},
                     {"All files", {}}},
                    doc_.project().mesh);
    }
    if (ImGui::BeginMenu("Open recent", !recent_.empty())) {
      for (const auto& r : recent_)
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
    if (ImGui::MenuItem("Export...", "Ctrl+E", false, mesh_ != nullptr)) {
      browser_purpose_ = BrowserPurpose::Export;
      browser_.open("Export mesh", true,
                    {{"glTF binary", {".glb"}}, {"glTF", {".gltf"}}, {"OBJ", {".obj"}},
                     {"PLY", {".ply"}}, {"STL", {".stl"}}, {"OFF", {".off"}}},
                    doc_.project().mesh, "geotext.glb");
    }
    if (ImGui::MenuItem("Export text only...", nullptr, false, mesh_ != nullptr)) {
      browser_purpose_ = BrowserPurpose::ExportTextOnly;
      browser_.open("Export the text solid", true,
                    {{"glTF binary", {".glb"}}, {"glTF", {".gltf"}}, {"OBJ", {".obj"}},
                     {"PLY", {".ply"}}, {"STL", {".stl"}}, {"OFF", {".off"}}},
                    doc_.project().mesh, "geotext-text.glb");
    }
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

void EditorApp::draw_text_panel() {
  ImGuiViewport* vp = ImGui::GetMainViewport();
  // Below the menu bar and above the status bar (WorkPos is not final on the first frame).
  const float top = ImGui::GetFrameHeight() + 8;
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 8, vp->Pos.y + top), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, vp->Size.y - top - ImGui::GetFrameHeight() * 2.5f),
                           ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Text")) {
    ImGui::End();
    return;
  }
  if (!mesh_) {
    ImGui::TextWrapped("Open a mesh (File > Open, or drop a file on the window).");
    ImGui::End();
    return;
  }
  const auto& items = doc_.project().items;
  if (ImGui::BeginListBox("##items", ImVec2(-1, ImGui::GetTextLineHeightWithSpacing() * 4))) {
    for (size_t i = 0; i < items.size(); ++i) {
      std::string label = std::to_string(i + 1) + ": " + items[i].text + "##item" + std::to_string(i);
      if (ImGui::Selectable(label.c_str(), i == tool_.selected_item)) {
        tool_.selected_item = i;
        tool_.selected_point = -1;
      }
    }
    ImGui::EndListBox();
  }
  if (ImGui::Button("Add item")) {
    editor::add_item(doc_, editor::default_item(mesh_->geometry.bbox.diagonal()));
    tool_.selected_item = doc_.project().items.size() - 1;
    tool_.selected_point = -1;
  }
  ImGui::SameLine();
  if (ImGui::Button("Remove item") && tool_.selected_item < items.size()) {
    editor::remove_item(doc_, tool_.selected_item);
    tool_.selected_item = tool_.selected_item > 0 ? tool_.selected_item - 1 : 0;
    tool_.selected_point = -1;
  }
  if (tool_.selected_item < doc_.project().items.size()) {
    ImGui::Separator();
    draw_item_editor(tool_.selected_item);
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Show");
  ImGui::Checkbox("Outlines", &toggles_.outlines);
  ImGui::SameLine();
  ImGui::Checkbox("Control points", &toggles_.control_points);
  ImGui::Checkbox("OBB boxes", &toggles_.boxes);
  ImGui::SameLine();
  ImGui::Checkbox("Result", &render_.show_result);
  ImGui::Checkbox("Wireframe", &render_.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("Flat", &render_.flat);
  ImGui::SameLine();
  ImGui::Checkbox("Curve", &toggles_.curve);
  ImGui::End();
}

void EditorApp::draw_font_combo(ProjectItem& item, bool& changed, bool& activated,
                                bool& deactivated) {
  std::string shown = item.font.empty() ? "(default)" : item.font;
  if (ImGui::BeginCombo("Font", shown.c_str())) {
    if (!families_loaded_) {
      families_ = list_font_families();
      families_loaded_ = true;
    }
    ImGui::SetNextItemWidth(-1);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::InputTextWithHint("##filter", "search", &font_filter_);
    auto lower = [](std::string s) {
      for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return s;
    };
    std::string f = lower(font_filter_);
    if (ImGui::Selectable("(default)", item.font.empty())) {
      item.font.clear();
      changed = activated = deactivated = true;
    }
    for (const FontFamily& fam : families_) {
      if (!f.empty() && lower(fam.family).find(f) == std::string::npos) continue;
      if (ImGui::Selectable(fam.family.c_str(), item.font == fam.family)) {
        item.font = fam.family;
        changed = activated = deactivated = true;
      }
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("File...")) {
    browser_purpose_ = BrowserPurpose::FontFile;
    browser_.open("Open font file", false,
                  {{"Fonts", {".ttf", ".otf", ".ttc", ".otc"}}, {"All files", {}}},
                  "/usr/share/fonts");
  }
}

void EditorApp::draw_item_editor(size_t i) {
  ProjectItem item = doc_.project().items[i];
  WidgetEdit e;
  ImGui::PushItemWidth(-90);
  e.after_widget(ImGui::InputText("Text", &item.text));
  bool fc = false, fa = false, fd = false;
  draw_font_combo(item, fc, fa, fd);
  e.changed |= fc, e.activated |= fa, e.deactivated |= fd;
  const double diag = mesh_->geometry.bbox.diagonal();
  const double size_min = diag * 1e-3, size_max = diag;
  e.after_widget(ImGui::DragScalar("Size", ImGuiDataType_Double, &item.size, float(diag * 1e-3),
                                   &size_min, &size_max, "%.4g"));
  e.after_widget(ImGui::Checkbox("Fit to curve", &item.fit));
  const double sp_min = -0.5, sp_max = 2.0;
  e.after_widget(ImGui::DragScalar("Spacing", ImGuiDataType_Double, &item.spacing, 0.005f,
                                   &sp_min, &sp_max, "%.3f em"));
  const double st_min = 0.0, st_max = diag * 10;
  e.after_widget(ImGui::DragScalar("Start", ImGuiDataType_Double, &item.start, float(diag * 1e-3),
                                   &st_min, &st_max, "%.4g"));
  int align = static_cast<int>(item.align);
  e.after_widget(ImGui::Combo("Align", &align, "start\0center\0end\0"));
  item.align = static_cast<Align>(align);
  int mapping = static_cast<int>(item.mapping);
  e.after_widget(ImGui::Combo("Mapping", &mapping, "static\0dynamic\0"));
  item.mapping = static_cast<Mapping>(mapping);
  e.after_widget(ImGui::SliderInt("Samples", &item.samples, 1, 16));

  // The offset slider spans -depth..+depth: 0 imprints, + embosses, - engraves.
  if (i >= offset_range_.size()) offset_range_.resize(i + 1, 0.0);
  double& range = offset_range_[i];
  if (range <= 0) range = std::max(std::abs(item.offset), 0.15 * item.size);
  const double omin = -range, omax = range;
  // The value says what it does, so the middle of the slider reads "imprint", not just 0.
  const char* offset_format = item.offset > 0   ? "emboss %.4g"
                              : item.offset < 0 ? "engrave %.4g"
                                                : "imprint %.4g";
  e.after_widget(ImGui::SliderScalar("Offset", ImGuiDataType_Double, &item.offset, &omin, &omax,
                                     offset_format));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("+ embosses, - engraves, 0 imprints (cuts the outline only)");
  const double rmin = diag * 1e-4, rmax = diag * 0.5;
  ImGui::DragScalar("Depth range", ImGuiDataType_Double, &range, float(diag * 1e-4), &rmin, &rmax,
                    "+-%.4g");
  e.after_widget(ImGui::Checkbox("Text only", &item.text_only));
  // Through kNormalModeChoices, never a cast: the combo lists the default first, while
  // OffsetNormals keeps its order (Vertex, GlyphAverage, Smooth) for the project files.
  int nm = editor::normal_mode_choice(item.normal_mode);
  e.after_widget(ImGui::Combo(
      "Normals", &nm,
      +[](void*, int k, const char** out) {
        *out = to_string(editor::kNormalModeChoices[static_cast<size_t>(k)]);
        return true;
      },
      nullptr, static_cast<int>(editor::kNormalModeChoices.size())));
  item.normal_mode = editor::kNormalModeChoices[static_cast<size_t>(nm)];
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("offset direction: smooth = normals smoothed over 2 x the offset (falls "
                      "back wider, then to average, where that intersects); vertex = the "
                      "surface's own normals; average = one normal per glyph piece (the paper)");
  ImGui::PopItemWidth();

  if (e.activated) doc_.begin_gesture("edit text item");
  if (e.changed) editor::set_item(doc_, i, item, "edit text item");
  if (e.deactivated) doc_.end_gesture();

  bool closed = doc_.project().items[i].closed;
  if (ImGui::Checkbox("Closed curve", &closed)) editor::set_closed(doc_, i, closed);
  ImGui::SameLine();
  ImGui::Text("%zu points", doc_.project().items[i].curve.size());
  if (ImGui::Button("Delete point")) tool_.delete_selected_point(doc_);
  ImGui::SameLine();
  if (ImGui::Button("Clear curve"))
    doc_.edit("clear curve", [&](Project& p) { p.items[i].curve.clear(); });
  const ItemFront* pv = i < previews_.size() ? previews_[i].get() : nullptr;
  if (pv && !pv->error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.45f, 0.35f, 1));
    ImGui::TextWrapped("%s", pv->error.c_str());
    ImGui::PopStyleColor();
  }
  if (pv && pv->text && !pv->text->missing.empty()) {
    std::string m;
    for (const auto& s : pv->text->missing) m += s + " ";
    ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "missing glyphs: %s", m.c_str());
  }
  draw_validity(i);
}

// The exact check of the last build (the red faces in the view): valid, or why not and
// the largest valid offset of the same sign, one click away.
void EditorApp::draw_validity(size_t i) {
  if (!shown_.have_result()) return;
  const editor::ItemValidity v = editor::item_validity(shown_.result().report, shown_.result_items(), i);
  if (v.state == editor::ItemValidity::State::Unchecked) return;
  if (v.state == editor::ItemValidity::State::Valid) {
    ImGui::TextDisabled("valid solid (exact check)");
    return;
  }
  // The action first, the long sentence after it, so the button keeps its place.
  ImGui::TextColored(ImVec4(1, 0.3f, 0.25f, 1), "Not a valid solid (red faces)");
  if (v.max_valid_offset) {
    char value[32];
    std::snprintf(value, sizeof value, "%.4g", *v.max_valid_offset);
    ImGui::Text("Largest valid offset: %s", value);
    ImGui::SameLine();
    // While a build runs the value belongs to the inputs before the last edit.
    ImGui::BeginDisabled(shown_.building());
    const std::string use = std::string("Use ") + value;
    if (ImGui::Button(use.c_str())) editor::use_largest_valid_offset(doc_, i, v);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("sets the offset to %.6g (one undo step)", *v.max_valid_offset);
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.6f, 0.5f, 1));
  ImGui::TextWrapped("%s", v.reason.c_str());
  ImGui::PopStyleColor();
}

void EditorApp::draw_status_bar() {
  ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = ImGui::GetFrameHeight() * 1.6f;
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x, vp->WorkPos.y + vp->WorkSize.y - h));
  ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x, h));
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                           ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing;
  ImGui::Begin("##status", nullptr, flags);
  double curve_ms = 0, layout_ms = 0;
  for (const auto& p : previews_) curve_ms += p->curve_ms(), layout_ms += p->shape_ms + p->layout_ms;
  ImGui::Text("curve %.1f ms | layout %.1f ms", curve_ms, layout_ms);
  ImGui::SameLine();
  if (shown_.building()) {
    ImGui::TextColored(ImVec4(0.6f, 0.8f, 1, 1), "| building...");
  } else if (shown_.have_result()) {
    const StageTimes& t = shown_.result().report.times;
    ImGui::Text("| mapping %.1f  outlines %.1f  self-int. %.1f  collision %.1f  text %.1f  total %.1f ms",
                t.outline_mapping_ms, t.curve_generation_ms, t.self_intersection_ms,
                t.collision_ms, t.text_generation_ms, t.total_ms);
  }
  // The build's report holds the curve's and the layout's warnings too; before a build the
  // preview's are shown.
  std::vector<const std::string*> warnings;
  if (shown_.have_result()) {
    for (const auto& w : shown_.result().report.warnings) warnings.push_back(&w);
  } else {
    for (const auto& p : previews_) {
      if (p->curve) {
        for (const auto& w : p->curve->snapped.warnings) warnings.push_back(&w);
        for (const auto& w : p->curve->curve.warnings) warnings.push_back(&w);
      }
      if (p->text)
        for (const auto& w : p->text->warnings) warnings.push_back(&w);
    }
  }
  if (!warnings.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.75f, 0.3f, 1), "| %zu warnings", warnings.size());
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      for (const std::string* w : warnings) ImGui::TextUnformatted(w->c_str());
      ImGui::EndTooltip();
    }
  }
  if (shown_.have_result() && !shown_.building() && !shown_.result().report.valid_solid) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.3f, 0.25f, 1), "| not a valid solid (red faces)");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", shown_.result().report.invalid_reason.c_str());
  }
  if (!shown_.error().empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "| %s", shown_.error().c_str());
  }
  if (!status_.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(status_error_ ? ImVec4(1, 0.4f, 0.35f, 1) : ImVec4(0.7f, 0.7f, 0.7f, 1),
                       "| %s", status_.c_str());
  }
  if (doc_.dirty()) {
    ImGui::SameLine();
    ImGui::TextUnformatted("| unsaved");
  }
  ImGui::End();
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
                doc_.file().value_or(doc_.project().mesh), "project.json");
}

void EditorApp::draw_modals() {
  if (loading_.valid()) {
    ImGui::OpenPopup("Loading");
    if (ImGui::BeginPopupModal("Loading", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - loading_since_).count();
      ImGui::Text("Loading %s", loading_path_.c_str());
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
      LoadedScene s;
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
