// The front half of one item's pipeline; see item_stages.h.
#include "core/project/item_stages.h"

#include "core/base/errors.h"
#include "core/base/timing.h"
#include "core/logo/logo_glyph_run.h"
#include "core/logo/read_svg_logo.h"
#include "core/project/pipeline.h"

namespace geotext {
namespace {

bool same_curve(const ProjectItem& a, const ProjectItem& b) {
  if (a.closed != b.closed || a.curve.size() != b.curve.size()) return false;
  for (size_t i = 0; i < a.curve.size(); ++i) {
    const ProjectCurvePoint &p = a.curve[i], &q = b.curve[i];
    if (p.face != q.face || p.bary != q.bary || p.position != q.position) return false;
  }
  return true;
}

bool same_shape(const ProjectItem& a, const ProjectItem& b) {
  return a.text == b.text && a.svg == b.svg && a.font == b.font && a.variations == b.variations;
}

bool same_layout(const ProjectItem& a, const ProjectItem& b) {
  return a.size == b.size && a.fit == b.fit && a.mapping == b.mapping && a.spacing == b.spacing &&
         a.start == b.start && a.align == b.align && a.samples == b.samples &&
         a.line_spacing == b.line_spacing;
}

bool same_build(const ProjectItem& a, const ProjectItem& b) {
  return a.offset == b.offset && a.text_only == b.text_only && a.normal_mode == b.normal_mode;
}

}  // namespace

StageDirty stage_changes(const ProjectItem& before, const ProjectItem& after) {
  StageDirty d;
  d.curve = !same_curve(before, after);
  d.shape = !same_shape(before, after);
  d.layout = d.curve || d.shape || !same_layout(before, after);
  d.build = d.layout || !same_build(before, after);
  return d;
}

std::vector<std::string> ItemCurve::warnings() const {
  std::vector<std::string> w = snapped.warnings;
  w.insert(w.end(), curve.warnings.begin(), curve.warnings.end());
  return w;
}

ItemCurve make_item_curve(const PipelineMesh& mesh, const ProjectItem& item, const SnapOptions& snap,
                          int samples_per_span) {
  ItemCurve out;
  auto t0 = Clock::now();
  out.snapped = snap_curve_points(mesh.geometry, mesh.query, item.curve, snap);
  out.points.reserve(out.snapped.points.size());
  for (const SnappedPoint& s : out.snapped.points) out.points.push_back(s.point);
  out.snap_ms = ms_since(t0);
  t0 = Clock::now();
  CurveOptions co;
  co.closed = item.closed;
  co.samples_per_span = samples_per_span;
  out.curve = make_placement_curve(mesh.geometry, out.points, co);
  out.curve_ms = ms_since(t0);
  return out;
}

GlyphRun shape_item(FontCache& fonts, const ProjectItem& item, const ShapeOptions& options) {
  // A logo is one glyph read from its file: neither the font nor shaping applies.
  if (!item.svg.empty()) return make_logo_run(read_svg_logo(item.svg), item.svg.filename().string());
  return shape_text(fonts.get(item.font, item.variations), item.text, options);
}

MappedText layout_item(const PipelineMesh& mesh, const ProjectItem& item,
                       const PlacementCurve& curve, const GlyphRun& run, LayoutTimings* timings,
                       std::function<void(const MappedText&, int)> on_glyph_placed) {
  LayoutOptions options = layout_options(item);
  options.on_glyph_placed = std::move(on_glyph_placed);
  return layout_text(mesh.geometry, curve, run, options, timings);
}

LayoutOptions layout_options(const ProjectItem& item) {
  LayoutOptions o;
  o.size = item.size;
  o.fit = item.fit;
  o.mapping = item.mapping;
  o.start = item.start;
  o.align = item.align;
  o.spacing = item.spacing;
  o.samples = item.samples;
  o.line_spacing = item.line_spacing;
  return o;
}

std::shared_ptr<const ItemFront> update_item_front(const PipelineMesh& mesh,
                                                   const ProjectItem& item, FontCache& fonts,
                                                   const FrontOptions& options,
                                                   const ItemFront* previous,
                                                   const ProjectItem* previous_item,
                                                   StageRuns* runs) {
  StageDirty dirty;
  dirty.curve = dirty.shape = dirty.layout = dirty.build = true;
  if (previous && previous_item) dirty = stage_changes(*previous_item, item);
  auto front = std::make_shared<ItemFront>();
  if (!dirty.layout) {  // nothing of the front half changed: the same parts
    *front = *previous;
    return front;
  }
  auto before = [&](PipelineStage s) {
    if (options.before_stage) options.before_stage(s);
  };
  // A stage's InputError ends the front there (ItemFront::error, ::failure).
  auto attempt = [&](auto&& stage) {
    try {
      stage();
      return true;
    } catch (const InputError& e) {
      front->error = e.what();
      front->failure = std::current_exception();
      return false;
    }
  };

  if (!dirty.curve && previous->curve) {
    front->curve = previous->curve;
  } else {
    const size_t need = item.closed ? 3 : 2;
    if (options.short_curve_is_empty && item.curve.size() < need) return front;
    before(PipelineStage::Snap);
    before(PipelineStage::Curve);
    if (runs) ++runs->curves;
    if (!attempt([&] {
          front->curve = std::make_shared<const ItemCurve>(make_item_curve(mesh, item, options.snap));
        }))
      return front;
  }
  if (!front->curve || (item.text.empty() && item.svg.empty())) return front;

  before(PipelineStage::Layout);
  auto t0 = Clock::now();
  if (!dirty.shape && previous->run) {
    front->run = previous->run;
    front->shape_ms = previous->shape_ms;
  } else {
    if (runs) ++runs->shapes;
    if (!attempt([&] {
          front->run = std::make_shared<const GlyphRun>(shape_item(fonts, item, options.shape));
        })) {
      front->shape_ms = ms_since(t0);
      return front;
    }
    front->shape_ms = ms_since(t0);
  }
  if (runs) ++runs->layouts;
  t0 = Clock::now();
  attempt([&] {
    front->text = std::make_shared<const MappedText>(
        layout_item(mesh, item, front->curve->curve, *front->run, &front->layout_timings,
                    options.on_glyph_placed));
  });
  front->layout_ms = ms_since(t0);
  return front;
}

}  // namespace geotext
