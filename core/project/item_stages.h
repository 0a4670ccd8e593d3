// The front half of the pipeline for one text item, stage by stage: the item's points
// snapped onto the surface and the placement curve through them; its text shaped; the run
// laid out on the curve (docs/ARCHITECTURE.md, "The pipeline"). run_pipeline, the editor's
// live preview and the CLI's curve and layout verbs all go through these functions, and
// stage_changes says which of them an edit of the item makes stale, so that a caller that
// keeps the results (the editor) re-runs only those.
#pragma once

#include <vector>

#include "core/curve/placement_curve.h"
#include "core/font/glyph_run.h"
#include "core/font/shape_text.h"
#include "core/layout/layout_text.h"
#include "core/layout/mapped_text.h"
#include "core/project/project.h"
#include "core/project/snap_curve_points.h"

namespace geotext {

struct PipelineMesh;
class FontCache;

// Which stages of an item an edit makes stale; each implies the ones after it.
struct StageDirty {
  bool curve = false;   // the points or closed: snap and placement curve
  bool shape = false;   // the text or font: shaping
  bool layout = false;  // the mapped outlines (a curve, shape or layout option change)
  bool build = false;   // the cut-and-offset patch (anything above, or offset, text-only, normals)
  bool any() const { return curve || shape || layout || build; }
};
StageDirty stage_changes(const ProjectItem& before, const ProjectItem& after);

// Stage 1: the snapped points and the placement curve through them. Throws InputError for a
// point too far from the surface (named by snap.point_name) or a curve that cannot be built.
struct ItemCurve {
  SnapCurveResult snapped;
  std::vector<SurfacePoint> points;  // the snapped surface points the curve interpolates
  PlacementCurve curve;
  double snap_ms = 0.0;
  double curve_ms = 0.0;
  std::vector<std::string> warnings() const;  // the snapping's, then the curve's
};
ItemCurve make_item_curve(const PipelineMesh& mesh, const ProjectItem& item,
                          const SnapOptions& snap = {},
                          int samples_per_span = CurveOptions{}.samples_per_span);

// Stage 2: the item's text shaped with its font (FontCache: one per thread that shapes).
GlyphRun shape_item(FontCache& fonts, const ProjectItem& item, const ShapeOptions& options = {});

// Stage 3: `run` laid out on `curve` with the item's layout options.
MappedText layout_item(const PipelineMesh& mesh, const ProjectItem& item,
                       const PlacementCurve& curve, const GlyphRun& run,
                       LayoutTimings* timings = nullptr);

// The layout options of a project item.
LayoutOptions layout_options(const ProjectItem& item);

}  // namespace geotext
