// The front half of the pipeline for one text item, stage by stage: the item's points
// snapped onto the surface and the placement curve through them; its text shaped; the run
// laid out on the curve (docs/ARCHITECTURE.md, "The pipeline"). update_item_front runs them
// in order, reusing what stage_changes says an edit left current; run_pipeline and the
// editor's staged items (staged_items.h) both go through it, and the CLI's curve and layout
// verbs call the stage functions they need.
#pragma once

#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <string>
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

// The checkpoints of a pipeline run, in order; each item goes through Snap..Build.
enum class PipelineStage { Snap, Curve, Layout, Build, Merge, Output, Check };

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

// Stage 2: the item's text shaped with its font (FontCache: one per thread that shapes), or
// its logo read as one glyph (core/logo) when `svg` is set; IoError / InputError for a bad logo.
GlyphRun shape_item(FontCache& fonts, const ProjectItem& item, const ShapeOptions& options = {});

// Stage 3: `run` laid out on `curve` with the item's layout options (`on_glyph_placed`: as
// LayoutOptions').
MappedText layout_item(const PipelineMesh& mesh, const ProjectItem& item,
                       const PlacementCurve& curve, const GlyphRun& run,
                       LayoutTimings* timings = nullptr,
                       std::function<void(const MappedText&, int)> on_glyph_placed = {});

// The layout options of a project item.
LayoutOptions layout_options(const ProjectItem& item);

// One item's front half as far as it got: what the editor draws while the item is edited
// and what the patch stage starts from. Parts are shared, immutable once made: an edit that
// leaves a stage current hands its part on to the next front without copying it.
struct ItemFront {
  std::shared_ptr<const ItemCurve> curve;  // null: not built (too few points, or `error`)
  std::shared_ptr<const GlyphRun> run;     // null: not shaped (no curve or no text, or `error`)
  std::shared_ptr<const MappedText> text;  // null: not laid out
  std::string error;          // the failing stage's message ("" when every stage ran)
  std::exception_ptr failure;  // that stage's InputError, for a caller that throws it on
  LayoutTimings layout_timings;
  double shape_ms = 0.0;
  double layout_ms = 0.0;
  // Every stage ran without an error: the patch stage can start from it.
  bool complete() const { return curve && run && text && error.empty(); }
  double curve_ms() const { return curve ? curve->snap_ms + curve->curve_ms : 0.0; }
};

struct FrontOptions {
  SnapOptions snap;
  ShapeOptions shape;
  // Too few points for a curve (2, or 3 when closed): an empty front without an error (the
  // editor while points are being clicked) rather than the curve stage's InputError.
  bool short_curve_is_empty = false;
  // Called before each stage that runs (Snap and Curve together, then Layout for shaping
  // and layout); may throw (a cancellation checkpoint), which propagates.
  std::function<void(PipelineStage)> before_stage;
  // Handed to the layout (LayoutOptions::on_glyph_placed): run_pipeline builds glyph groups
  // from it while later glyphs are placed.
  std::function<void(const MappedText&, int)> on_glyph_placed;
};

// How often each stage ran (tests and the editor's status line observe these).
struct StageRuns {
  uint64_t curves = 0;   // snap + placement curve
  uint64_t shapes = 0;   // font lookup + HarfBuzz shaping
  uint64_t layouts = 0;  // layout_text
};

// The front half of `item` on `mesh`. With `previous` (the front of `previous_item`), only
// the stages stage_changes(previous_item, item) makes stale run; the others are taken from
// it. A stage's InputError stops there: `error` and `failure` say why, earlier parts are
// kept, later ones are null. Only the FontCache's thread may call it. `runs` counts the
// stages that ran.
std::shared_ptr<const ItemFront> update_item_front(const PipelineMesh& mesh,
                                                   const ProjectItem& item, FontCache& fonts,
                                                   const FrontOptions& options,
                                                   const ItemFront* previous = nullptr,
                                                   const ProjectItem* previous_item = nullptr,
                                                   StageRuns* runs = nullptr);

}  // namespace geotext
