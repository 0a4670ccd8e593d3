// The Text panel (the items, the selected item's settings, its preview's message and its
// exact check, what the view shows) and the status bar, as functions over the state they
// read and edit: EditorApp owns that state and calls them once per frame.
#include "editor/gui/text_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "core/base/errors.h"
#include "editor/app/commands.h"
#include "editor/app/item_validity.h"

namespace geotext::gui {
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

// The font combo with its search field; true when "File..." was pressed.
bool draw_font_combo(TextPanelState& state, ProjectItem& item, bool& changed, bool& activated,
                     bool& deactivated);
// The selected item's settings; which file button was pressed.
PanelRequest draw_item_editor(TextPanelState& state, const TextPanelScene& scene, size_t i);
void draw_validity(const TextPanelScene& scene, size_t i);
void draw_printing(TextPanelState& state, const TextPanelScene& scene);

}  // namespace

// What the item list shows for an item: its text, or its logo's file name.
std::string item_label(const ProjectItem& item) {
  if (!item.svg.empty()) return item.svg.filename().string() + " (logo)";
  std::string text = item.text;  // one row per item: its lines joined by " / "
  for (size_t at; (at = text.find('\n')) != std::string::npos;) text.replace(at, 1, " / ");
  return text;
}

PanelRequest draw_text_panel(TextPanelState& state, const TextPanelScene& scene) {
  PanelRequest request = PanelRequest::None;
  ImGuiViewport* vp = ImGui::GetMainViewport();
  // Below the menu bar and above the status bar (WorkPos is not final on the first frame).
  const float top = ImGui::GetFrameHeight() + 8;
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 8, vp->Pos.y + top), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, vp->Size.y - top - ImGui::GetFrameHeight() * 2.5f),
                           ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Text")) {
    ImGui::End();
    return PanelRequest::None;
  }
  if (!scene.mesh) {
    ImGui::TextWrapped("Open a mesh (File > Open, or drop a file on the window).");
    ImGui::End();
    return PanelRequest::None;
  }
  const auto& items = scene.doc.project().items;
  if (ImGui::BeginListBox("##items", ImVec2(-1, ImGui::GetTextLineHeightWithSpacing() * 4))) {
    for (size_t i = 0; i < items.size(); ++i) {
      std::string label = std::to_string(i + 1) + ": " + item_label(items[i]) + "##item" + std::to_string(i);
      if (ImGui::Selectable(label.c_str(), i == scene.tool.selected_item)) {
        scene.tool.selected_item = i;
        scene.tool.selected_point = -1;
      }
    }
    ImGui::EndListBox();
  }
  if (ImGui::Button("Add item")) {
    editor::add_item(scene.doc, editor::default_item(scene.mesh->geometry.bbox.diagonal()));
    scene.tool.selected_item = scene.doc.project().items.size() - 1;
    scene.tool.selected_point = -1;
  }
  ImGui::SameLine();
  if (ImGui::Button("Remove item") && scene.tool.selected_item < items.size()) {
    editor::remove_item(scene.doc, scene.tool.selected_item);
    scene.tool.selected_item = scene.tool.selected_item > 0 ? scene.tool.selected_item - 1 : 0;
    scene.tool.selected_point = -1;
  }
  if (scene.tool.selected_item < scene.doc.project().items.size()) {
    ImGui::Separator();
    request = draw_item_editor(state, scene, scene.tool.selected_item);
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Show");
  ImGui::Checkbox("Outlines", &scene.toggles.outlines);
  ImGui::SameLine();
  ImGui::Checkbox("Control points", &scene.toggles.control_points);
  ImGui::Checkbox("OBB boxes", &scene.toggles.boxes);
  ImGui::SameLine();
  ImGui::Checkbox("Result", &scene.render.show_result);
  ImGui::Checkbox("Wireframe", &scene.render.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("Flat", &scene.render.flat);
  ImGui::SameLine();
  ImGui::Checkbox("Curve", &scene.toggles.curve);
  draw_printing(state, scene);
  ImGui::End();
  return request;
}

void draw_status_bar(const StatusBarScene& scene) {
  ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = ImGui::GetFrameHeight() * 1.6f;
  // The scale bar, bottom right of the view: a round length at the depth of the orbit centre.
  const editor::ScaleBar bar = editor::scale_bar(scene.camera, vp->Size.y, 160.0);
  if (bar.pixels > 0) {
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const float right = vp->Pos.x + vp->Size.x - 24, y = vp->WorkPos.y + vp->WorkSize.y - h - 18;
    const float left = right - static_cast<float>(bar.pixels);
    const ImU32 colour = IM_COL32(230, 230, 230, 220);
    draw->AddLine(ImVec2(left, y), ImVec2(right, y), colour, 2.0f);
    draw->AddLine(ImVec2(left, y - 5), ImVec2(left, y + 5), colour, 2.0f);
    draw->AddLine(ImVec2(right, y - 5), ImVec2(right, y + 5), colour, 2.0f);
    char label[48];
    std::snprintf(label, sizeof label, "%g %s", bar.length, unit_symbol(scene.doc.project().unit).c_str());
    const ImVec2 size = ImGui::CalcTextSize(label);
    draw->AddText(ImVec2(0.5f * (left + right) - 0.5f * size.x, y - size.y - 6), colour, label);
  }
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x, vp->WorkPos.y + vp->WorkSize.y - h));
  ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x, h));
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                           ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing;
  ImGui::Begin("##status", nullptr, flags);
  if (scene.mesh) {  // the model's size, in the unit every length of the panel is shown in
    const Vec3 size = scene.mesh->geometry.bbox.extent();
    ImGui::Text("model %.4g x %.4g x %.4g %s |", size.x, size.y, size.z,
                unit_symbol(scene.doc.project().unit).c_str());
    ImGui::SameLine();
  }
  double curve_ms = 0, layout_ms = 0;
  for (const auto& p : scene.previews) curve_ms += p->curve_ms(), layout_ms += p->shape_ms + p->layout_ms;
  ImGui::Text("curve %.1f ms | layout %.1f ms", curve_ms, layout_ms);
  ImGui::SameLine();
  if (scene.shown.building()) {
    ImGui::TextColored(ImVec4(0.6f, 0.8f, 1, 1), "| building...");
  } else if (scene.shown.have_result()) {
    const StageTimes& t = scene.shown.result().report.times;
    ImGui::Text("| mapping %.1f  outlines %.1f  self-int. %.1f  collision %.1f  text %.1f  total %.1f ms",
                t.outline_mapping_ms, t.curve_generation_ms, t.self_intersection_ms,
                t.collision_ms, t.text_generation_ms, t.total_ms);
  }
  // The build's report holds the curve's and the layout's warnings too; before a build the
  // preview's are shown.
  std::vector<const std::string*> warnings;
  if (scene.shown.have_result()) {
    for (const auto& w : scene.shown.result().report.warnings) warnings.push_back(&w);
  } else {
    for (const auto& p : scene.previews) {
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
  if (scene.shown.have_result() && !scene.shown.building() && !scene.shown.result().report.valid_solid) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.3f, 0.25f, 1), "| not a valid solid (red faces)");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", scene.shown.result().report.invalid_reason.c_str());
  }
  if (!scene.shown.error().empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "| %s", scene.shown.error().c_str());
  }
  if (!scene.status.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(scene.status_error ? ImVec4(1, 0.4f, 0.35f, 1) : ImVec4(0.7f, 0.7f, 0.7f, 1),
                       "| %s", scene.status.c_str());
  }
  if (scene.doc.dirty()) {
    ImGui::SameLine();
    ImGui::TextUnformatted("| unsaved");
  }
  ImGui::End();
}


namespace {

bool draw_font_combo(TextPanelState& state, ProjectItem& item, bool& changed, bool& activated,
                     bool& deactivated) {
  std::string shown = item.font.empty() ? "(default)" : item.font;
  if (ImGui::BeginCombo("Font", shown.c_str())) {
    if (!state.families_loaded) {
      state.families = list_font_families();
      state.families_loaded = true;
    }
    ImGui::SetNextItemWidth(-1);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::InputTextWithHint("##filter", "search", &state.font_filter);
    auto lower = [](std::string s) {
      for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return s;
    };
    std::string f = lower(state.font_filter);
    if (ImGui::Selectable("(default)", item.font.empty())) {
      item.font.clear();
      changed = activated = deactivated = true;
    }
    for (const FontFamily& fam : state.families) {
      if (!f.empty() && lower(fam.family).find(f) == std::string::npos) continue;
      if (ImGui::Selectable(fam.family.c_str(), item.font == fam.family)) {
        item.font = fam.family;
        changed = activated = deactivated = true;
      }
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  return ImGui::SmallButton("File...");
}

// A slider per axis of a variable font (weight, width, ...), at the item's values or the
// font's own; "Reset" goes back to the font's instance. Nothing for a static font.
void draw_font_axes(ProjectItem& item, WidgetEdit& e) {
  std::optional<Font> font;
  try {
    font = load_font(item.font);
  } catch (const FontError&) {
    return;  // the preview shows the font's error
  }
  if (font->axes().empty()) return;
  for (size_t k = 0; k < font->axes().size(); ++k) {
    const FontAxis& axis = font->axes()[k];
    if (axis.hidden) continue;
    auto it = std::find_if(item.variations.begin(), item.variations.end(),
                           [&](const FontVariation& v) { return v.axis == axis.tag; });
    double value = it != item.variations.end() ? it->value : font->variations()[k].value;
    const std::string label = (axis.name.empty() ? axis.tag : axis.name) + "##axis_" + axis.tag;
    const bool moved = ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &value, &axis.min,
                                           &axis.max, "%.0f");
    if (moved) {
      if (it != item.variations.end()) it->value = value;
      else item.variations.push_back({axis.tag, value});
    }
    e.after_widget(moved);
  }
  if (!item.variations.empty()) {
    if (ImGui::SmallButton("Reset axes")) {
      item.variations.clear();
      e.changed = e.activated = e.deactivated = true;
    }
  }
}

PanelRequest draw_item_editor(TextPanelState& state, const TextPanelScene& scene, size_t i) {
  ProjectItem item = scene.doc.project().items[i];
  WidgetEdit e;
  PanelRequest request = PanelRequest::None;
  ImGui::PushItemWidth(-90);
  if (item.svg.empty()) {
    // One row per line of the text; Enter commits as in a one-line field, Ctrl+Enter starts
    // a new line (a line parallel to the curve, docs/USER_GUIDE.md).
    const int text_lines = 1 + static_cast<int>(std::count(item.text.begin(), item.text.end(), '\n'));
    const float text_height = ImGui::GetTextLineHeight() * float(std::min(text_lines, 6)) +
                              ImGui::GetStyle().FramePadding.y * 2.0f;
    e.after_widget(ImGui::InputTextMultiline("Text", &item.text, ImVec2(ImGui::CalcItemWidth(), text_height),
                                             ImGuiInputTextFlags_CtrlEnterForNewLine));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Ctrl+Enter starts a new line");
    ImGui::SameLine();
    if (ImGui::SmallButton("Logo...")) request = PanelRequest::LogoFile;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("lay an SVG logo along the curve instead of the text");
    bool fc = false, fa = false, fd = false;
    if (draw_font_combo(state, item, fc, fa, fd)) request = PanelRequest::FontFile;
    e.changed |= fc, e.activated |= fa, e.deactivated |= fd;
    draw_font_axes(item, e);
  } else {
    // A logo replaces the text and the font; its filled shapes are one glyph, Size high.
    ImGui::Text("Logo: %s", item.svg.filename().string().c_str());
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\nfilled shapes only: strokes and colours are ignored", item.svg.string().c_str());
    if (ImGui::SmallButton("Logo...")) request = PanelRequest::LogoFile;
    ImGui::SameLine();
    if (ImGui::SmallButton("Use text")) {
      item.svg.clear();
      if (item.text.empty()) item.text = "GeoText";
      e.changed = true;
    }
  }
  const double diag = scene.mesh->geometry.bbox.diagonal();
  const double size_min = diag * 1e-3, size_max = diag;
  const std::string u = "%.4g " + unit_symbol(scene.doc.project().unit);  // lengths in its unit
  e.after_widget(ImGui::DragScalar("Size", ImGuiDataType_Double, &item.size, float(diag * 1e-3),
                                   &size_min, &size_max, u.c_str()));
  e.after_widget(ImGui::Checkbox("Fit to curve", &item.fit));
  const double sp_min = -0.5, sp_max = 2.0;
  const float row = ImGui::CalcItemWidth();
  ImGui::PushItemWidth(row * 0.45f);
  e.after_widget(ImGui::DragScalar("##spacing", ImGuiDataType_Double, &item.spacing, 0.005f,
                                   &sp_min, &sp_max, "%.3f em"));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("extra letter spacing");
  ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
  const double ls_min = 0.3, ls_max = 5.0;
  ImGui::SetNextItemWidth(row * 0.55f - ImGui::GetStyle().ItemInnerSpacing.x);
  e.after_widget(ImGui::DragScalar("Spacing", ImGuiDataType_Double, &item.line_spacing, 0.01f,
                                   &ls_min, &ls_max, "lines %.2f x"));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("letter spacing | distance between lines, in line heights");
  ImGui::PopItemWidth();
  const double st_min = 0.0, st_max = diag * 10;
  e.after_widget(ImGui::DragScalar("Start", ImGuiDataType_Double, &item.start, float(diag * 1e-3),
                                   &st_min, &st_max, u.c_str()));
  int align = static_cast<int>(item.align);
  e.after_widget(ImGui::Combo("Align", &align, "start\0center\0end\0"));
  item.align = static_cast<Align>(align);
  int mapping = static_cast<int>(item.mapping);
  e.after_widget(ImGui::Combo("Mapping", &mapping, "static\0dynamic\0"));
  item.mapping = static_cast<Mapping>(mapping);
  e.after_widget(ImGui::SliderInt("Samples", &item.samples, 1, 16));

  // The offset slider spans -depth..+depth: 0 imprints, + embosses, - engraves.
  if (i >= state.offset_range.size()) state.offset_range.resize(i + 1, 0.0);
  double& range = state.offset_range[i];
  if (range <= 0) range = std::max(std::abs(item.offset), 0.15 * item.size);
  const double omin = -range, omax = range;
  // The value says what it does, so the middle of the slider reads "imprint", not just 0.
  const std::string offset_format = std::string(item.offset > 0   ? "emboss "
                                                : item.offset < 0 ? "engrave "
                                                                  : "imprint ") + u;
  e.after_widget(ImGui::SliderScalar("Offset", ImGuiDataType_Double, &item.offset, &omin, &omax,
                                     offset_format.c_str()));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("+ embosses, - engraves, 0 imprints (cuts the outline only)");
  const double rmin = diag * 1e-4, rmax = diag * 0.5;
  ImGui::DragScalar("Depth range", ImGuiDataType_Double, &range, float(diag * 1e-4), &rmin, &rmax,
                    ("+-" + u).c_str());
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

  if (e.activated) scene.doc.begin_gesture("edit text item");
  if (e.changed) editor::set_item(scene.doc, i, item, "edit text item");
  if (e.deactivated) scene.doc.end_gesture();

  bool closed = scene.doc.project().items[i].closed;
  if (ImGui::Checkbox("Closed curve", &closed)) editor::set_closed(scene.doc, i, closed);
  ImGui::SameLine();
  ImGui::Text("%zu points", scene.doc.project().items[i].curve.size());
  if (ImGui::Button("Delete point")) scene.tool.delete_selected_point(scene.doc);
  ImGui::SameLine();
  if (ImGui::Button("Clear curve"))
    scene.doc.edit("clear curve", [&](Project& p) { p.items[i].curve.clear(); });
  const ItemFront* pv = i < scene.previews.size() ? scene.previews[i].get() : nullptr;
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
  draw_validity(scene, i);
  return request;
}

// For a 3D printer: the model's size in the project's unit, and the printability check of
// the last build (findings marked on the model in magenta).
void draw_printing(TextPanelState& state, const TextPanelScene& scene) {
  ImGui::Separator();
  const std::string unit = unit_symbol(scene.doc.project().unit);
  const Vec3 size = scene.mesh->geometry.bbox.max - scene.mesh->geometry.bbox.min;
  ImGui::Text("Model %.4g x %.4g x %.4g %s", size.x, size.y, size.z, unit.c_str());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(60);
  static const LengthUnit kUnits[] = {LengthUnit::Millimeter, LengthUnit::Centimeter, LengthUnit::Meter,
                                      LengthUnit::Inch, LengthUnit::Foot, LengthUnit::Micrometer};
  if (ImGui::BeginCombo("Unit", unit.c_str())) {
    for (LengthUnit choice : kUnits)
      if (ImGui::Selectable(unit_symbol(choice).c_str(), choice == scene.doc.project().unit))
        editor::set_unit(scene.doc, choice);
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("what one mesh unit is (saved in the project, the 3MF's unit)");
  ImGui::Checkbox("Check printability", &state.check_printing);
  if (!state.check_printing) return;
  ImGui::SetNextItemWidth(90);
  ImGui::InputDouble("Min feature (mm)", &state.min_feature_mm, 0.05, 0.1, "%.3g");
  ImGui::SetNextItemWidth(90);
  ImGui::InputDouble("Min height (mm)", &state.min_height_mm, 0.05, 0.1, "%.3g");
  state.min_feature_mm = std::max(state.min_feature_mm, 0.0);
  state.min_height_mm = std::max(state.min_height_mm, 0.0);
  if (!scene.shown.have_result()) return;
  int shown = 0, total = 0;
  for (const ItemReport& item : scene.shown.result().report.items)
    for (const PrintFinding& f : item.printability) {
      if (++total > 8) continue;
      ++shown;
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.45f, 1, 1));
      ImGui::TextWrapped("%s", f.message.c_str());
      ImGui::PopStyleColor();
    }
  if (total == 0) ImGui::TextDisabled("printable: no stroke, gap or height below the minimum");
  if (total > shown) ImGui::TextDisabled("... and %d more (status bar warnings)", total - shown);
}

// The exact check of the last build (the red faces in the view): valid, or why not and
// the largest valid offset of the same sign, one click away.
void draw_validity(const TextPanelScene& scene, size_t i) {
  if (!scene.shown.have_result()) return;
  const editor::ItemValidity v = editor::item_validity(scene.shown.result().report, scene.shown.result_items(), i);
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
    ImGui::Text("Largest valid offset: %s %s", value, unit_symbol(scene.doc.project().unit).c_str());
    ImGui::SameLine();
    // While a build runs the value belongs to the inputs before the last edit.
    ImGui::BeginDisabled(scene.shown.building());
    const std::string use = std::string("Use ") + value;
    if (ImGui::Button(use.c_str())) editor::use_largest_valid_offset(scene.doc, i, v);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("sets the offset to %.6g (one undo step)", *v.max_valid_offset);
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.6f, 0.5f, 1));
  ImGui::TextWrapped("%s", v.reason.c_str());
  ImGui::PopStyleColor();
}

}  // namespace
}  // namespace geotext::gui
