// The live part of the editor's pipeline for one text item: snapped points -> placement
// curve -> shaped run -> mapped outlines. Cheap enough to run inside a frame while a point
// is dragged; the cut-and-offset build runs on the BuildJob worker instead. The stages are
// separate functions so LivePreview (live_preview.h) re-runs only the ones an edit touched.
#pragma once

#include <string>
#include <vector>

#include "core/font/shape_text.h"
#include "core/project/pipeline.h"

namespace geotext::editor {

struct ItemPreview {
  bool has_curve = false;   // enough points for a curve, and it was built
  bool has_text = false;    // the text was laid out on it
  std::string error;        // why not (a bad input message), "" when fine
  PlacementCurve curve;
  MappedText text;
  double curve_ms = 0.0;    // snapping + placement curve
  double layout_ms = 0.0;   // shaping + layout
};

// Every stage at once. Never throws on bad input: the message goes to `error` and what
// could be built is kept. `fonts` must not be shared with another thread's shaping
// (FreeType faces are not thread-safe).
ItemPreview preview_item(const PipelineMesh& mesh, const ProjectItem& item, FontCache& fonts);

// Stage 1: a fresh preview holding the placement curve through the item's snapped points
// (has_curve false without enough points; a bad point becomes `error`).
ItemPreview preview_curve(const PipelineMesh& mesh, const ProjectItem& item);
// The shaping options of the live preview (missing glyphs are data: a warning while
// editing, refused by the build).
ShapeOptions preview_shape_options();
// Stage 2: `run` (the item's text shaped) laid out on p.curve, which must exist. Clears and
// refills p.text, has_text and error; a layout error becomes `error`.
void preview_layout(const PipelineMesh& mesh, const ProjectItem& item, const GlyphRun& run,
                    ItemPreview& p);

}  // namespace geotext::editor
