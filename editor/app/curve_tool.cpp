#include "editor/app/curve_tool.h"

#include <algorithm>
#include <cmath>

#include "editor/app/commands.h"

namespace geotext::editor {

void CurveTool::reset() {
  selected_item = 0;
  selected_point = -1;
  hover.reset();
  hover_point = -1;
  button_.reset();
  dragged_ = drag_point_ = false;
}

std::optional<PickHit> CurveTool::pick(const CurveToolScene& scene, double x, double y) const {
  if (!scene.mesh) return std::nullopt;
  const Ray r = cursor_ray(scene.camera, x, y, scene.width, scene.height);
  return scene.mesh->query.pick(r.origin, r.dir);
}

int CurveTool::point_under_cursor(const CurveToolScene& scene, double x, double y,
                                  size_t* item) const {
  const auto& items = scene.doc.project().items;
  double best = kPointRadiusPx;
  int found = -1;
  // The selected item first, so its points win over overlapping ones.
  std::vector<size_t> order;
  if (selected_item < items.size()) order.push_back(selected_item);
  for (size_t i = 0; i < items.size(); ++i)
    if (i != selected_item) order.push_back(i);
  for (size_t i : order) {
    for (size_t k = 0; k < items[i].curve.size(); ++k) {
      const Vec3 s = project_to_screen(scene.camera, items[i].curve[k].position, scene.width,
                                       scene.height);
      if (s.z < -1 || s.z > 1) continue;
      const double d = std::hypot(s.x - x, s.y - y);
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

int CurveTool::insert_index(const CurveToolScene& scene, size_t item, const Vec3& at) const {
  const auto& curve = scene.doc.project().items[item].curve;
  if (item >= scene.previews.size() || !scene.previews[item]->curve)
    return static_cast<int>(curve.size());
  const PlacementCurve& c = scene.previews[item]->curve->curve;
  size_t best = 0;
  double best_d = 1e300;
  for (size_t i = 0; i < c.positions.size(); ++i) {
    const double d = glm::length(c.positions[i] - at);
    if (d < best_d) best_d = d, best = i;
  }
  // The span whose knots enclose the nearest sample; the new point goes between them.
  for (size_t k = 0; k + 1 < c.knots.size(); ++k)
    if (static_cast<int>(best) >= c.knots[k] && static_cast<int>(best) < c.knots[k + 1])
      return static_cast<int>(k + 1);
  return static_cast<int>(curve.size());
}

size_t CurveTool::ensure_item(EditorDocument& doc, const PipelineMesh* mesh) {
  if (doc.project().items.empty()) {
    add_item(doc, default_item(mesh ? mesh->geometry.bbox.diagonal() : 1.0));
    selected_item = 0;
  }
  selected_item = std::min(selected_item, doc.project().items.size() - 1);
  return selected_item;
}

void CurveTool::delete_selected_point(EditorDocument& doc) {
  const auto& items = doc.project().items;
  if (selected_item >= items.size() || selected_point < 0 ||
      selected_point >= static_cast<int>(items[selected_item].curve.size()))
    return;
  delete_point(doc, selected_item, static_cast<size_t>(selected_point));
  selected_point = std::min(selected_point,
                            static_cast<int>(doc.project().items[selected_item].curve.size()) - 1);
}

void CurveTool::update(CurveToolScene& scene, const MouseFrame& m) {
  EditorDocument& doc = scene.doc;
  const bool over_ui = m.over_ui && !button_;
  const double dx = m.x - last_x_, dy = m.y - last_y_;

  if (!over_ui && !(drag_point_ && dragged_)) {
    hover = pick(scene, m.x, m.y);
    size_t it = 0;
    hover_point = point_under_cursor(scene, m.x, m.y, &it);
    if (hover_point >= 0 && it != selected_item) hover_point = -1;
  } else if (over_ui) {
    hover.reset();
    hover_point = -1;
  }

  if (!button_ && !over_ui && m.pressed) {
    button_ = *m.pressed;
    press_x_ = m.x, press_y_ = m.y;
    dragged_ = drag_point_ = false;
    if (*button_ == MouseButton::Left) {
      size_t it = 0;
      const int k = point_under_cursor(scene, m.x, m.y, &it);
      if (k >= 0) {
        selected_item = it;
        selected_point = k;
        drag_point_ = true;
      }
    }
  }

  if (button_) {
    if (!dragged_ && std::hypot(m.x - press_x_, m.y - press_y_) > kDragThresholdPx) {
      dragged_ = true;
      if (drag_point_) doc.begin_gesture("move curve point");
    }
    if (dragged_ && (dx != 0 || dy != 0)) {
      if (*button_ == MouseButton::Left && drag_point_) {
        // The point slides over the surface: re-pick under the cursor every move.
        if (auto hit = pick(scene, m.x, m.y)) {
          move_point(doc, selected_item, static_cast<size_t>(selected_point),
                     curve_point(hit->point, hit->position));
          hover = hit;
        }
      } else if (*button_ == MouseButton::Left) {
        orbit(scene.camera, dx, dy);
      } else {
        pan(scene.camera, dx, dy, scene.height);
      }
    }
    if (m.released == button_) {
      if (!dragged_) {
        if (*button_ == MouseButton::Left && !drag_point_) {
          if (auto hit = pick(scene, m.x, m.y)) {
            const size_t item = ensure_item(doc, scene.mesh);
            const ProjectCurvePoint cp = curve_point(hit->point, hit->position);
            if (m.ctrl && doc.project().items[item].curve.size() >= 2) {
              const int at = insert_index(scene, item, hit->position);
              insert_point(doc, item, static_cast<size_t>(at), cp);
              selected_point = at;
            } else {
              append_point(doc, item, cp);
              selected_point = static_cast<int>(doc.project().items[item].curve.size()) - 1;
            }
          } else {
            selected_point = -1;
          }
        } else if (*button_ == MouseButton::Right) {
          size_t it = 0;
          const int k = point_under_cursor(scene, m.x, m.y, &it);
          if (k >= 0) {
            selected_item = it;
            selected_point = k;
            delete_selected_point(doc);
          }
        }
      }
      if (drag_point_ && dragged_) doc.end_gesture();
      button_.reset();
      dragged_ = drag_point_ = false;
    }
  }

  if (!over_ui && m.wheel != 0.0) {
    const Ray r = cursor_ray(scene.camera, m.x, m.y, scene.width, scene.height);
    const Vec3 toward = hover ? hover->position
                              : r.origin + r.dir * glm::dot(scene.camera.target - r.origin, r.dir);
    zoom_toward(scene.camera, std::pow(0.85, m.wheel), toward);
  }
  last_x_ = m.x, last_y_ = m.y;
}

}  // namespace geotext::editor
