#include "editor/app/preview_overlay.h"

namespace geotext::editor {
namespace {

glm::vec4 rgba(float r, float g, float b, float a = 1.0f) { return {r, g, b, a}; }

void line(OverlayLines& o, const Vec3& a, const Vec3& b, glm::vec4 c) {
  o.lines.push_back({glm::vec3(a), c});
  o.lines.push_back({glm::vec3(b), c});
}

void polyline(OverlayLines& o, const std::vector<Vec3>& pts, bool closed, glm::vec4 c) {
  for (size_t i = 0; i + 1 < pts.size(); ++i) line(o, pts[i], pts[i + 1], c);
  if (closed && pts.size() > 2) line(o, pts.back(), pts.front(), c);
}

}  // namespace

void build_overlay_lines(const MeshGeometry& geom, const std::vector<ProjectItem>& items,
                         const std::vector<ItemPreview>& previews, const OverlayView& view,
                         OverlayLines& out) {
  out.lines.clear();
  out.small_points.clear();
  out.large_points.clear();
  std::vector<Vec3> pts;
  for (size_t i = 0; i < items.size() && i < previews.size(); ++i) {
    const bool sel = i == view.selected_item;
    const ItemFront& pv = *previews[i];
    if (view.curve) {
      if (pv.curve) {
        polyline(out, pv.curve->curve.positions, pv.curve->curve.closed,
                 sel ? rgba(0.2f, 0.85f, 1.0f) : rgba(0.2f, 0.55f, 0.7f));
      } else {
        pts.clear();
        for (const auto& c : items[i].curve) pts.push_back(c.position);
        polyline(out, pts, false, rgba(0.6f, 0.6f, 0.6f));
      }
    }
    if (pv.text) {
      for (const MappedGlyph& g : pv.text->glyphs) {
        if (view.outlines)
          for (const MappedContour& c : g.contours) {
            pts.clear();
            for (const SurfacePoint& sp : c.path.points) pts.push_back(position(geom, sp));
            polyline(out, pts, true,
                     c.winding > 0 ? rgba(1.0f, 0.9f, 0.2f) : rgba(0.9f, 0.6f, 1.0f));
          }
        if (view.boxes) {
          bool bad = g.colliding || g.self_intersecting;
          for (int k = 0; k < 4; ++k)
            line(out, g.box[k], g.box[(k + 1) % 4],
                 bad ? rgba(1, 0.2f, 0.2f) : rgba(1.0f, 0.3f, 0.8f));
        }
        if (view.control_points)
          for (const SurfacePoint& sp : g.control_points)
            out.small_points.push_back({glm::vec3(position(geom, sp)), rgba(1, 1, 1)});
      }
    }
    for (size_t k = 0; k < items[i].curve.size() && view.point_markers; ++k) {
      glm::vec4 c = !sel ? rgba(0.3f, 0.45f, 0.9f)
                    : static_cast<int>(k) == view.selected_point ? rgba(1.0f, 0.25f, 0.2f)
                    : static_cast<int>(k) == view.hover_point    ? rgba(1.0f, 1.0f, 1.0f)
                                                                 : rgba(0.15f, 0.5f, 1.0f);
      out.large_points.push_back({glm::vec3(items[i].curve[k].position), c});
    }
  }
  if (view.hover && view.hover_point < 0)
    out.small_points.push_back({glm::vec3(*view.hover), rgba(0.3f, 1.0f, 0.4f)});
}

}  // namespace geotext::editor
