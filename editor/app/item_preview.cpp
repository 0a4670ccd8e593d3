#include "editor/app/item_preview.h"

#include "core/base/errors.h"
#include "core/base/timing.h"
#include "core/font/shape_text.h"
#include "core/layout/layout_text.h"
#include "core/project/snap_curve_points.h"

namespace geotext::editor {

ItemPreview preview_curve(const PipelineMesh& mesh, const ProjectItem& item) {
  ItemPreview p;
  const size_t need = item.closed ? 3 : 2;
  if (item.curve.size() < need) return p;
  auto t0 = Clock::now();
  try {
    SnapCurveResult snapped = snap_curve_points(mesh.geometry, mesh.query, item.curve);
    std::vector<SurfacePoint> pts;
    pts.reserve(snapped.points.size());
    for (const SnappedPoint& s : snapped.points) pts.push_back(s.point);
    CurveOptions co;
    co.closed = item.closed;
    p.curve = make_placement_curve(mesh.geometry, pts, co);
    p.has_curve = true;
  } catch (const InputError& e) {
    p.error = e.what();
  }
  p.curve_ms = ms_since(t0);
  return p;
}

ShapeOptions preview_shape_options() {
  ShapeOptions so;
  so.allow_missing = true;
  return so;
}

void preview_layout(const PipelineMesh& mesh, const ProjectItem& item, const GlyphRun& run,
                    ItemPreview& p) {
  GEOTEXT_ASSERT(p.has_curve, "preview_layout needs the item's curve");
  p.text = MappedText();
  p.has_text = false;
  p.error.clear();
  auto t0 = Clock::now();
  try {
    p.text = layout_text(mesh.geometry, p.curve, run, layout_options(item));
    p.has_text = true;
  } catch (const InputError& e) {
    p.error = e.what();
  }
  p.layout_ms = ms_since(t0);
}

ItemPreview preview_item(const PipelineMesh& mesh, const ProjectItem& item, FontCache& fonts) {
  ItemPreview p = preview_curve(mesh, item);
  if (!p.has_curve || item.text.empty()) return p;
  auto t0 = Clock::now();
  GlyphRun run;
  try {
    run = shape_text(fonts.get(item.font), item.text, preview_shape_options());
  } catch (const InputError& e) {
    p.error = e.what();
    p.layout_ms = ms_since(t0);
    return p;
  }
  const double shape_ms = ms_since(t0);
  preview_layout(mesh, item, run, p);
  p.layout_ms += shape_ms;
  return p;
}

}  // namespace geotext::editor
