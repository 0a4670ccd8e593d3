// What the mouse does in the 3D view (docs/USER_GUIDE.md, "The workflow"): a left click on
// the model appends a curve point to the selected item (with Ctrl, inserts it into the span
// nearest the click); a left drag that starts on a point slides it over the surface, one
// undo step per drag; any other left drag orbits; a right click on a point deletes it; a
// right or middle drag pans; the wheel zooms toward the point under the cursor. GL-free:
// the editor hands it the frame's mouse state in window pixels, so tests can drive it.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/geodesic/surface_query.h"
#include "core/project/pipeline.h"
#include "editor/app/camera.h"
#include "editor/app/document.h"
#include "editor/app/live_preview.h"

namespace geotext::editor {

enum class MouseButton { Left, Right, Middle };

// One frame's mouse: where the cursor is, what was pressed or released this frame.
struct MouseFrame {
  double x = 0.0, y = 0.0;  // window pixels, y down
  bool over_ui = false;     // the UI wants the mouse (a panel is under the cursor)
  std::optional<MouseButton> pressed = std::nullopt;   // a button went down this frame
  std::optional<MouseButton> released = std::nullopt;  // a button went up this frame
  bool ctrl = false;
  double wheel = 0.0;  // wheel steps this frame, + away from the user
};

// What the tool reads and edits; owned by the editor.
struct CurveToolScene {
  EditorDocument& doc;
  Camera& camera;
  const PipelineMesh* mesh = nullptr;        // null: nothing loaded (clicks do nothing)
  const std::vector<ItemPreview>& previews;  // the items' curves, for Ctrl+click insertion
  double width = 1.0, height = 1.0;          // the window in pixels
};

class CurveTool {
 public:
  static constexpr double kDragThresholdPx = 4.0;  // a press that moves less is a click
  static constexpr double kPointRadiusPx = 9.0;    // a click this close to a point grabs it

  // The frame's mouse input: hover, clicks, drags and the wheel.
  void update(CurveToolScene& scene, const MouseFrame& mouse);
  // Deletes the selected point (the Delete key, a right click on a point).
  void delete_selected_point(EditorDocument& doc);
  // The selected item, adding one when the document has none.
  size_t ensure_item(EditorDocument& doc, const PipelineMesh* mesh);
  // Forget the selection and the gesture (a new document).
  void reset();
  // The button held since a press outside the UI (its release ends the gesture).
  std::optional<MouseButton> held() const { return button_; }
  bool dragging_point() const { return drag_point_ && dragged_; }

  // The curve point within kPointRadiusPx of (x, y), the selected item's first; -1 if none.
  int point_under_cursor(const CurveToolScene& scene, double x, double y, size_t* item) const;
  // Where a point at `at` goes in `item`'s curve: after the knot before the span nearest it.
  int insert_index(const CurveToolScene& scene, size_t item, const Vec3& at) const;

  size_t selected_item = 0;
  int selected_point = -1;        // in the selected item's curve, -1: none
  std::optional<PickHit> hover;   // the surface under the cursor
  int hover_point = -1;           // the selected item's point under the cursor, -1: none

 private:
  std::optional<PickHit> pick(const CurveToolScene& scene, double x, double y) const;
  std::optional<MouseButton> button_;  // held since a press outside the UI
  double press_x_ = 0, press_y_ = 0, last_x_ = 0, last_y_ = 0;
  bool dragged_ = false, drag_point_ = false;
};

}  // namespace geotext::editor
