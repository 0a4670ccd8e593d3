// Exporting from the editor: a valid result is planned as valid and written; an invalid
// one (an engraving through a thin plate) is planned with its reason and written only when
// write_export is called, which the editor does only on "Export anyway".
#include "editor/app/export_plan.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/base/errors.h"
#include "core/mesh/load_mesh.h"
#include "core/patch/apply_patch.h"
#include "tests/editor/thin_plate.h"
#include "tests/support/test_support.h"

namespace geotext::editor {
namespace {
namespace fs = std::filesystem;

TEST(ExportPlan, ValidResultIsPlannedValidAndWritten) {
  fs::path dir = geotext::test::make_temp_dir("export_plan");
  FontCache fonts;
  ExportPlan plan = make_export_plan(test::thin_plate(), {test::plate_item(-0.5 * test::kPlateThickness)},
                                     false, dir / "ok.ply", fonts);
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
  FontCache fonts;
  ExportPlan plan = make_export_plan(test::thin_plate(), {test::plate_item(-3 * test::kPlateThickness)},
                                     false, dir / "bad.glb", fonts);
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
  FontCache fonts;
  ExportPlan plan = make_export_plan(test::thin_plate(), {test::plate_item(0.0)}, true,
                                     dir / "text.obj", fonts);
  ASSERT_EQ(plan.result.report.items.size(), 1u);
  EXPECT_TRUE(plan.result.report.items[0].text_only);
  EXPECT_DOUBLE_EQ(plan.result.report.items[0].offset, 0.1 * 0.4);
  EXPECT_THROW(make_export_plan(test::thin_plate(), {}, true, dir / "none.obj", fonts), InputError);
  // No text, whole mesh: the base as it is, not judged.
  ExportPlan base = make_export_plan(test::thin_plate(), {}, false, dir / "base.off", fonts);
  EXPECT_FALSE(base.has_text);
  EXPECT_TRUE(base.valid_solid);
  write_export(test::thin_plate(), base);
  EXPECT_EQ(load_mesh(dir / "base.off").mesh.n_faces(), test::thin_plate().mesh.n_faces());
  fs::remove_all(dir);
}

// Export takes the worker's build: a result built without the output mesh (as BuildJob runs
// it) is planned by applying its patch, without building again (the report, timings
// included, is the build's own), and its verdict is the build's.
TEST(ExportPlan, TheWorkersBuildIsExportedAsBuilt) {
  fs::path dir = geotext::test::make_temp_dir("export_plan");
  FontCache fonts;
  PipelineOptions worker;
  worker.build_output = false;
  worker.check_output = false;
  for (double offset : {-0.5 * test::kPlateThickness, -3 * test::kPlateThickness}) {
    const PipelineResult built = run_pipeline(test::thin_plate(), {test::plate_item(offset)}, fonts, worker);
    ASSERT_EQ(built.output.n_faces(), 0u);
    const ExportPlan plan = export_plan_from_build(test::thin_plate(), built, dir / "built.ply");
    EXPECT_TRUE(plan.has_text);
    EXPECT_EQ(plan.valid_solid, built.report.valid_solid);
    EXPECT_EQ(plan.valid_solid, offset > -test::kPlateThickness);
    EXPECT_EQ(plan.invalid_reason, built.report.invalid_reason);
    EXPECT_EQ(plan.result.report.times.total_ms, built.report.times.total_ms);
    std::vector<bool> text;
    const Mesh expected = apply_patch(test::thin_plate().mesh, built.patch, &text);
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

}  // namespace
}  // namespace geotext::editor
