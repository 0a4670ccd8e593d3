// The one-call pipeline (docs/ARCHITECTURE.md, "The pipeline"): project items on a mesh ->
// snapped curve points -> placement curve (core/curve) -> shaped run (core/font) -> mapped
// outlines (core/layout) -> cut, label and build (core/cut, core/patch) -> one TextPatch on
// the untouched base and, optionally, the output mesh, with a Report in the GeoText paper's
// columns.
// The editor calls it on every edit, so the per-mesh state (PipelineMesh) and the loaded
// fonts (FontCache) are built once and passed in.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/patch/build_text.h"
#include "core/patch/text_patch.h"
#include "core/curve/placement_curve.h"
#include "core/font/font.h"
#include "core/geodesic/mesh_geometry.h"
#include "core/geodesic/surface_query.h"
#include "core/layout/mapped_text.h"
#include "core/layout/printability.h"
#include "core/mesh/load_mesh.h"
#include "core/mesh/mesh.h"
#include "core/project/base_check.h"
#include "core/project/item_stages.h"
#include "core/project/project.h"
#include "core/project/report.h"

namespace geotext {

// Everything the pipeline needs per mesh, built once per mesh load (O(mesh)); read-only and
// shareable across threads afterwards.
struct PipelineMesh {
  // Reads `path` straight into `mesh` (OpenMesh meshes cannot be moved, only copied) and
  // builds the caches; with `start_base_check` the base check starts once they are built.
  // Throws IoError as load_mesh does.
  PipelineMesh(const std::filesystem::path& path, bool start_base_check);
  // The caches for a copy of `mesh`; the base check is not started.
  PipelineMesh(const Mesh& mesh, std::string file, LoadReport load);

  Mesh mesh;              // the base mesh; never modified
  LoadReport load;        // what the loader repaired or dropped (empty if generated)
  std::string file;       // where it came from, for the report ("" if generated)
  // The base's own self-intersections and topology, checked once (core/project/base_check.h).
  std::unique_ptr<BaseCheckTask> base_check;
  MeshGeometry geometry;  // core/geodesic cache
  SurfaceQuery query;     // closest-point snapping and picking
  // The base's vertices no face uses, which every output drops (apply_patch_to_copy): found
  // once here, so that a run never passes over the whole mesh for them.
  std::vector<int> unused_vertices;
  double load_ms = 0.0;   // reading the file and building these caches (load_pipeline_mesh)
};
// Builds the caches for `mesh` (garbage-collected, triangles only); the base check is not
// started (run_pipeline or the caller starts it).
std::shared_ptr<const PipelineMesh> make_pipeline_mesh(Mesh mesh, std::string file = "",
                                                       LoadReport load = {});
// load_mesh(path) and the caches, timed in load_ms. With `start_base_check` (what builds
// need) the base check starts in the background once they are built; a caller that only
// lays text out leaves it unstarted. Throws IoError as load_mesh does.
std::shared_ptr<const PipelineMesh> load_pipeline_mesh(const std::filesystem::path& path,
                                                       bool start_base_check = true);

// Loaded fonts by spec ("" = the default font), so repeated runs do not reopen files.
// Thread-safe.
class FontCache {
 public:
  // load_font(spec, variations) the first time; throws FontError
  Font get(const std::string& spec, const std::vector<FontVariation>& variations = {});

 private:
  std::mutex mutex_;
  std::map<std::string, Font> fonts_;
};

struct PipelineOptions {
  bool build_output = true;  // build the output mesh (the editor can draw base + patch instead)
  bool check_output = true;  // closed/manifold check of the output mesh (O(output), needs it built)
  // The base's own exact self-intersection check (PipelineMesh::base_check, once per mesh,
  // started when the run starts so that it overlaps the items' builds). Base face pairs that
  // intersect and stay in the output make report.valid_solid false; a text-only result
  // holds no base face and does not wait for it.
  bool check_base = true;
  double max_snap_fraction = 0.05;  // of the bbox diagonal: a farther curve point is an InputError
  // When a built item intersects, search the largest valid offset of the same sign
  // (BuildOptions::find_max_valid_offset; a few more builds of that item's offset).
  bool find_max_valid_offset = true;
  // Also build each embossed or engraved item's text part: its own watertight solid along
  // the same directions (build_text's text_part), merged into PipelineResult::text_part by
  // build_output. A 3MF keeps it as a separate part (core/project/model_parts.h).
  bool text_parts = false;
  // Printability (core/layout/printability.h), in mesh units; 0 leaves a check out. The
  // findings go to each item's report (ItemReport::printability) and its warnings.
  double min_feature = 0.0;
  double min_height = 0.0;
  std::string unit_suffix;  // after numbers in the findings' messages (" mm")
  // Names point `point` of item `item` in messages; default "items[0].curve[3]".
  std::function<std::string(size_t item, size_t point)> point_name;
  // Cooperative cancellation: once *cancel is true (set from any thread) the run throws
  // Cancelled (core/base/errors.h) at its next checkpoint: before each stage of each item,
  // between build_text's steps (cut, label, offset, checks) and before merge, output and
  // check. Nothing is returned then. The flag must outlive the call. A plain atomic rather
  // than std::stop_token: core/patch takes the same pointer, and a caller can reuse one
  // flag for run after run.
  const std::atomic<bool>* cancel = nullptr;
  // Called at every checkpoint that passed, with the stage about to run and its item
  // (SIZE_MAX for merge, output and check), on the thread running the pipeline: progress
  // for a UI, and what tests observe.
  std::function<void(PipelineStage stage, size_t item)> on_stage;
};

struct PipelineItemResult {
  std::vector<SurfacePoint> curve_points;  // the snapped points the curve interpolates
  PlacementCurve curve;
  MappedText text;
  TextPatch patch;  // this item alone, on the base
  TextPatch text_part;  // PipelineOptions::text_parts: the item's text solid (empty: imprint / not asked)
  BuildReport build;  // core/patch's own figures and local checks
};

struct PipelineResult {
  std::vector<PipelineItemResult> items;
  TextPatch patch;                     // every item's patch merged, on the base
  Mesh output;                         // base + patch, or the text solids alone (text_only)
  std::vector<bool> output_text_faces;  // per output face: true = text (SaveOptions::text_faces)
  Mesh text_part;  // the items' text parts merged (PipelineOptions::text_parts), else empty
  Report report;
};

// Runs every item. Items are built independently on the base and merged; two items whose
// patches replace a common base face are refused (InputError naming both), as are a mix of
// text_only and attached items. Each item's solid is checked exactly (core/patch), and the
// items against each other; an invalid result is returned, not thrown, with
// report.valid_solid false and report.invalid_reason saying why (the CLI refuses to write it,
// the editor shows it). Bad input (curve off the surface, offset not finite or
// larger than the bbox diagonal, text off a boundary or over the curve's end, a
// non-manifold region under the text, outlines that bound no consistent region) throws
// InputError with a specific message; options.cancel stops it with Cancelled.
// `fronts` (empty, or one per item): item i starts from fronts[i] when it is complete (the
// editor's preview of the same item, update_item_front), skipping its Snap, Curve and Layout
// stages; a null or incomplete entry is computed here. A front must be current for its item.
PipelineResult run_pipeline(const PipelineMesh& mesh, const std::vector<ProjectItem>& items,
                            FontCache& fonts, const PipelineOptions& options = {},
                            const std::vector<std::shared_ptr<const ItemFront>>& fronts = {});

// The output mesh of a built result (what options.build_output adds): base + merged patch,
// or the text solids alone for a text-only patch, with output_text_faces and the output
// counts and time in the report. For a result built without the output (the editor's
// worker), so that exporting it writes the patch that was built instead of building again.
void build_output(const PipelineMesh& mesh, PipelineResult& result);

// `item` with its curve replaced by the snapped points of `result` (face, barycentrics and
// their surface position), as a project file should store them.
ProjectItem with_snapped_curve(const MeshGeometry& geom, const ProjectItem& item,
                               const PipelineItemResult& result);

}  // namespace geotext
