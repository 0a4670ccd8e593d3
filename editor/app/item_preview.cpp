#include "editor/app/item_preview.h"

#include "core/base/errors.h"
#include "core/base/timing.h"
#include "core/font/shape_text.h"
#include "core/project/item_stages.h"

namespace geotext::editor {

ItemPreview preview_curve(const PipelineMesh& mesh, const ProjectItem& item) {
  ItemPreview p;
  const size_t need = item.closed ? 3 : 2;
  if (item.curve.size() < need) return p;
  auto t0 = Clock::now();
  try {
    ItemCurve ic = make_item_curve(mesh, item);
    p.curve = std::move(ic.curve);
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
    p.text = layout_item(mesh, item, p.curve, run);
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
    run = shape_item(fonts, item, preview_shape_options());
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
