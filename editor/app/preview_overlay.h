// The overlay lines and points the editor draws over the mesh (curves, mapped outlines,
// collision boxes, control points, curve point markers, the hover marker), built from the
// layout previews without GL so the UI thread's per-frame work is benchmarked and tested
// (tests/bench/editor_drag_bench.cpp). editor/gui copies it into the renderer's Overlay.
// O(outline points + curve points), never O(mesh).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/geodesic/mesh_geometry.h"
#include "core/project/project.h"
#include "editor/app/live_preview.h"

namespace geotext::editor {

struct OverlayVertex {
  glm::vec3 p;
  glm::vec4 c;
};

struct OverlayLines {
  std::vector<OverlayVertex> lines;  // pairs
  std::vector<OverlayVertex> small_points, large_points;
};

struct OverlayView {
  bool curve = true, outlines = true, control_points = false, boxes = false;
  bool point_markers = true;  // the clicked curve points (off for --screenshot)
  size_t selected_item = 0;
  int selected_point = -1, hover_point = -1;
  std::optional<Vec3> hover;  // the surface point under the cursor
};

// Refills `out` (its capacity is reused from frame to frame).
void build_overlay_lines(const MeshGeometry& geom, const std::vector<ProjectItem>& items,
                         const std::vector<ItemPreview>& previews, const OverlayView& view,
                         OverlayLines& out);

}  // namespace geotext::editor
