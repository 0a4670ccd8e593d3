// Exporting from the editor: the export worker makes the file's mesh from the build on
// screen (nothing rebuilt) or builds text only from the previews; no pipeline stage runs on
// the calling (UI) thread. A valid result is planned as valid and written; an invalid one
// (an engraving through a thin plate) is planned with its reason and written only when
// write_export is called, which the editor does only on "Export anyway".
#include "editor/app/export_plan.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <mutex>
#include <thread>

#include "core/base/errors.h"
#include "core/mesh/load_mesh.h"
#include "core/patch/apply_patch.h"
#include "tests/editor/thin_plate.h"
#include "tests/support/test_support.h"

namespace geotext::editor {
namespace {
namespace fs = std::filesystem;

// What the editor's build worker delivers for the plate item: no output mesh.
PipelineResult worker_build(double offset) {
  FontCache fonts;
  PipelineOptions worker;
  worker.build_output = false;
  worker.check_output = false;
  return run_pipeline(test::thin_plate(), {test::plate_item(offset)}, fonts, worker);
}

// Runs `req` on an export worker as the editor does and plans what it delivers.
ExportPlan run_export(BuildJob& job, BuildRequest req, const fs::path& path) {
  job.request(std::move(req));
  auto out = job.wait();
  if (!out) ADD_FAILURE() << "the export worker delivered nothing";
  if (out && !out->ok) throw InputError(out->error);
  return export_plan(path, out ? std::move(out->result) : PipelineResult());
}

TEST(ExportPlan, ValidResultIsPlannedValidAndWritten) {
  fs::path dir = geotext::test::make_temp_dir("export_plan");
  BuildJob job;
  auto built = std::make_shared<const PipelineResult>(worker_build(-0.5 * test::kPlateThickness));
  ExportPlan plan = run_export(job, export_request(test::thin_plate_ptr(), built), dir / "ok.ply");
  EXPECT_TRUE(plan.has_text);
  EXPECT_TRUE(plan.valid_solid) << plan.invalid_reason;
  EXPECT_TRUE(plan.invalid_reason.empty());
  EXPECT_FALSE(fs::exists(dir / "ok.ply"));  // planning writes nothing
  write_export(test::thin_plate(), plan);
  Mesh out = load_mesh(dir / "ok.ply").mesh;
  EXPECT_EQ(out.n_faces(), plan.result.output.n_faces());
  EXPECT_GT(out.n_faces(), test::thin_plate().mesh.n_faces());
  fs::remove_all(dir);
}

TEST(ExportPlan, InvalidResultCarriesItsReasonAndIsNotWrittenByPlanning) {
  fs::path dir = geotext::test::make_temp_dir("export_plan");
  BuildJob job;
  auto built = std::make_shared<const PipelineResult>(worker_build(-3 * test::kPlateThickness));
  ExportPlan plan = run_export(job, export_request(test::thin_plate_ptr(), built), dir / "bad.glb");
  EXPECT_TRUE(plan.has_text);
  EXPECT_FALSE(plan.valid_solid);
  EXPECT_NE(plan.invalid_reason.find("not a valid solid"), std::string::npos) << plan.invalid_reason;
  EXPECT_FALSE(fs::exists(dir / "bad.glb"));
  write_export(test::thin_plate(), plan);  // "Export anyway"
  EXPECT_GT(fs::file_size(dir / "bad.glb"), 0u);
  fs::remove_all(dir);
}

TEST(ExportPlan, TextOnlyImprintGetsAThicknessAndNoTextIsAnError) {
  fs::path dir = geotext::test::make_temp_dir("export_plan");
  const std::vector<ProjectItem> items{test::plate_item(0.0)};
  LivePreview live;
  live.update(test::thin_plate(), items);
  std::vector<ItemPreview> fronts;
  const auto buildable = buildable_items(items, live.previews(), nullptr, &fronts);
  ASSERT_EQ(buildable.size(), 1u);
  BuildJob job;
  ExportPlan plan = run_export(
      job, text_only_export_request(test::thin_plate_ptr(), buildable, fronts), dir / "text.obj");
  ASSERT_EQ(plan.result.report.items.size(), 1u);
  EXPECT_TRUE(plan.result.report.items[0].text_only);
  EXPECT_DOUBLE_EQ(plan.result.report.items[0].offset, 0.1 * 0.4);
  EXPECT_TRUE(plan.valid_solid) << plan.invalid_reason;
  EXPECT_GT(plan.result.output.n_faces(), 0u);
  EXPECT_THROW(text_only_export_request(test::thin_plate_ptr(), {}, {}), InputError);
  // No text, whole mesh: the base as it is, not judged.
  ExportPlan base = base_mesh_plan(dir / "base.off");
  EXPECT_FALSE(base.has_text);
  EXPECT_TRUE(base.valid_solid);
  write_export(test::thin_plate(), base);
  EXPECT_EQ(load_mesh(dir / "base.off").mesh.n_faces(), test::thin_plate().mesh.n_faces());
  fs::remove_all(dir);
}

// Export takes the worker's build: a result built without the output mesh (as BuildJob runs
// it) gets its patch applied, without building again (the report, timings included, is the
// build's own), and its verdict is the build's.
TEST(ExportPlan, TheWorkersBuildIsExportedAsBuilt) {
  fs::path dir = geotext::test::make_temp_dir("export_plan");
  BuildJob job;
  for (double offset : {-0.5 * test::kPlateThickness, -3 * test::kPlateThickness}) {
    auto built = std::make_shared<const PipelineResult>(worker_build(offset));
    ASSERT_EQ(built->output.n_faces(), 0u);
    const ExportPlan plan =
        run_export(job, export_request(test::thin_plate_ptr(), built), dir / "built.ply");
    EXPECT_TRUE(plan.has_text);
    EXPECT_EQ(plan.valid_solid, built->report.valid_solid);
    EXPECT_EQ(plan.valid_solid, offset > -test::kPlateThickness);
    EXPECT_EQ(plan.invalid_reason, built->report.invalid_reason);
    EXPECT_EQ(plan.result.report.times.total_ms, built->report.times.total_ms);
    std::vector<bool> text;
    const Mesh expected = apply_patch(test::thin_plate().mesh, built->patch, &text);
    ASSERT_EQ(plan.result.output.n_faces(), expected.n_faces());
    EXPECT_EQ(plan.result.output_text_faces, text);
    for (auto f : expected.faces()) {
      auto a = expected.fv_range(f).begin();
      auto b = plan.result.output.fv_range(OpenMesh::FaceHandle(f.idx())).begin();
      for (int k = 0; k < 3; ++k, ++a, ++b) ASSERT_EQ(a->idx(), b->idx()) << "face " << f.idx();
    }
    EXPECT_EQ(plan.result.report.counts.output_faces, static_cast<int>(expected.n_faces()));
    write_export(test::thin_plate(), plan);
    EXPECT_EQ(load_mesh(dir / "built.ply").mesh.n_faces(), expected.n_faces());
  }
  fs::remove_all(dir);
}

// The stage counters of both exports: every stage that runs, runs on the export worker;
// the build on screen is exported with its Output stage alone, a text-only export starts
// from the previews (no Snap, Curve or Layout), and the previews are not recomputed.
TEST(ExportPlan, ExportsRunNoStageOnTheCallingThread) {
  const std::vector<ProjectItem> items{test::plate_item(-0.5 * test::kPlateThickness)};
  LivePreview live;
  live.update(test::thin_plate(), items);
  const StageRuns before = live.counters();
  std::vector<ItemPreview> fronts;
  const auto buildable = buildable_items(items, live.previews(), nullptr, &fronts);
  ASSERT_EQ(buildable.size(), 1u);

  std::mutex mutex;
  std::vector<PipelineStage> stages;
  size_t on_caller = 0;
  const auto caller = std::this_thread::get_id();
  auto observe = [&](BuildRequest& req) {
    req.options.on_stage = [&](PipelineStage s, size_t) {
      std::lock_guard<std::mutex> lock(mutex);
      stages.push_back(s);
      if (std::this_thread::get_id() == caller) ++on_caller;
    };
  };
  BuildJob job;
  fs::path dir = geotext::test::make_temp_dir("export_plan");
  BuildRequest shown = export_request(
      test::thin_plate_ptr(), std::make_shared<const PipelineResult>(worker_build(-0.05)));
  observe(shown);
  ExportPlan plan = run_export(job, std::move(shown), dir / "shown.ply");
  EXPECT_EQ(stages, std::vector<PipelineStage>{PipelineStage::Output});
  EXPECT_GT(plan.result.output.n_faces(), test::thin_plate().mesh.n_faces());

  stages.clear();
  BuildRequest text = text_only_export_request(test::thin_plate_ptr(), buildable, fronts);
  observe(text);
  plan = run_export(job, std::move(text), dir / "text.ply");
  EXPECT_EQ(stages, (std::vector<PipelineStage>{PipelineStage::Build, PipelineStage::Merge,
                                                PipelineStage::Output}));
  EXPECT_TRUE(plan.result.patch.text_only);
  EXPECT_EQ(on_caller, 0u);
  EXPECT_EQ(live.counters().curves, before.curves);
  EXPECT_EQ(live.counters().shapes, before.shapes);
  EXPECT_EQ(live.counters().layouts, before.layouts);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace geotext::editor
