#include "editor/app/live_preview.h"

#include "core/base/errors.h"
#include "core/base/timing.h"
#include "core/font/shape_text.h"
#include "editor/app/document.h"

namespace geotext::editor {

void LivePreview::clear() {
  previews_.clear();
  slots_.clear();
}

void LivePreview::layout_stage(const PipelineMesh& mesh, const ProjectItem& item, Slot& slot,
                               ItemPreview& p) {
  p.text = MappedText();
  p.has_text = false;
  p.layout_ms = 0.0;
  if (!p.has_curve || item.text.empty()) return;
  auto t0 = Clock::now();
  if (!slot.shaped || slot.shaped_font != item.font || slot.shaped_text != item.text) {
    ++counters_.shapes;
    slot.shaped = true;
    slot.shaped_font = item.font;
    slot.shaped_text = item.text;
    slot.shape_error.clear();
    slot.run = GlyphRun();
    try {
      slot.run = shape_item(fonts_, item, preview_shape_options());
    } catch (const InputError& e) {
      slot.shape_error = e.what();
    }
  }
  if (!slot.shape_error.empty()) {
    p.error = slot.shape_error;
    p.layout_ms = ms_since(t0);
    return;
  }
  const double shape_ms = ms_since(t0);
  ++counters_.layouts;
  preview_layout(mesh, item, slot.run, p);
  p.layout_ms += shape_ms;
}

size_t LivePreview::update(const PipelineMesh& mesh, const std::vector<ProjectItem>& items) {
  previews_.resize(items.size());
  slots_.resize(items.size());
  size_t recomputed = 0;
  for (size_t i = 0; i < items.size(); ++i) {
    const ProjectItem& item = items[i];
    Slot& slot = slots_[i];
    ItemPreview& p = previews_[i];
    StageDirty d;
    if (slot.valid) {
      d = stage_changes(slot.input, item);
    } else {
      d.curve = d.shape = d.layout = d.build = true;
    }
    if (!d.layout) continue;  // an offset change is the build's alone
    ++recomputed;
    if (d.curve) {
      ++counters_.curves;
      p = preview_curve(mesh, item);
    } else if (p.has_curve) {
      p.error.clear();  // the curve is fine; any error was the layout's
    }
    layout_stage(mesh, item, slot, p);
    slot.input = item;
    slot.valid = true;
  }
  return recomputed;
}

}  // namespace geotext::editor

namespace geotext::editor {

std::vector<ProjectItem> buildable_items(const std::vector<ProjectItem>& items,
                                         const std::vector<ItemPreview>& previews,
                                         std::vector<size_t>* index) {
  std::vector<ProjectItem> out;
  for (size_t i = 0; i < items.size(); ++i) {
    bool ok = i < previews.size() && previews[i].has_text && previews[i].error.empty() &&
              previews[i].text.missing.empty();
    if (!ok) continue;
    out.push_back(items[i]);
    if (index) index->push_back(i);
  }
  return out;
}

}  // namespace geotext::editor
