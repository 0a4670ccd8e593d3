// The Text panel and the status bar (editor/gui/text_panel.cpp): ImGui functions over the
// state they read and edit, which EditorApp owns.
#pragma once

#include <string>
#include <vector>

#include "core/font/font.h"
#include "core/project/pipeline.h"
#include "editor/app/curve_tool.h"
#include "editor/app/document.h"
#include "editor/app/live_preview.h"
#include "editor/app/shown_build.h"
#include "editor/gui/scene_renderer.h"

namespace geotext::gui {

// What the overlay shows.
struct ViewToggles {
  bool curve = true, outlines = true, control_points = false, boxes = false;
};

// The panel's own state, kept between frames.
struct TextPanelState {
  std::vector<FontFamily> families;  // listed the first time the font combo opens
  bool families_loaded = false;
  std::string font_filter;
  std::vector<double> offset_range;  // per item: the offset slider spans +-this
  // Printability (core/layout/printability.h), in millimetres: off until asked for.
  bool check_printing = false;
  double min_feature_mm = 0.4;  // a common nozzle
  double min_height_mm = 0.4;   // two 0.2 mm layers
};

// What the panel reads and edits, owned by the editor.
struct TextPanelScene {
  editor::EditorDocument& doc;
  editor::CurveTool& tool;  // the selection
  const PipelineMesh* mesh = nullptr;
  const std::vector<editor::ItemPreview>& previews;
  const editor::ShownBuild& shown;
  ViewToggles& toggles;
  RenderSettings& render;
};

// A file the user asked to pick for the selected item (the editor opens its file browser).
enum class PanelRequest { None, FontFile, LogoFile };

// The Text window; what file, if any, the user asked to pick.
PanelRequest draw_text_panel(TextPanelState& state, const TextPanelScene& scene);

struct StatusBarScene {
  const editor::EditorDocument& doc;
  const editor::Camera& camera;  // for the scale bar above the status bar
  const std::vector<editor::ItemPreview>& previews;
  const editor::ShownBuild& shown;
  const std::string& status;  // the last message
  bool status_error = false;
  const PipelineMesh* mesh = nullptr;  // its size in the project's unit; null: nothing open
};
// The bar along the window's bottom: stage times, warnings, validity, the last message.
void draw_status_bar(const StatusBarScene& scene);

}  // namespace geotext::gui
