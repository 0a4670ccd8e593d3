// The offset direction fields mixed per piece of text (docs/ARCHITECTURE.md, "Offset
// direction field"), on placements from the reliability sweep over the shared armadillo scan
// where no single field gives a valid solid: one glyph folds under the smoothed field and
// holds as a translation, the others need the field that follows the relief.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/patch/check_patch.h"
#include "core/project/pipeline.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

ProjectItem placed(const std::string& text, double offset, const std::vector<Vec3>& curve) {
  ProjectItem it;
  it.text = text;
  it.fit = true;
  it.offset = offset;
  it.mapping = Mapping::Static;
  for (const Vec3& p : curve) {
    ProjectCurvePoint c;
    c.position = p;
    it.curve.push_back(c);
  }
  return it;
}

class PipelineOffsetField : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto dir = test::test_meshes_dir();
    if (dir.empty() || !std::filesystem::exists(dir / "armadillo_43k.ply"))
      GTEST_SKIP() << "no armadillo_43k.ply in " << test::test_meshes_location();
    mesh_ = load_pipeline_mesh(dir / "armadillo_43k.ply");
  }

  void expect_valid_by_a_mix(const ProjectItem& item) {
    FontCache fonts;
    PipelineOptions po;
    po.find_max_valid_offset = false;
    const PipelineResult r = run_pipeline(*mesh_, {item}, fonts, po);
    ASSERT_EQ(r.items.size(), 1u);
    const BuildReport& b = r.items[0].build;
    EXPECT_TRUE(b.valid_solid) << b.invalid_reason;
    EXPECT_EQ(b.offset_field.rfind("per piece (", 0), 0u) << b.offset_field;
    EXPECT_TRUE(find_patch_intersections(mesh_->mesh, r.items[0].patch, &mesh_->query).empty());
    // A mix is only built once every field of the chain failed for the whole text (the
    // name says so); the paper's average alone, one of the mixed fields, is refused too.
    ProjectItem average = item;
    average.normal_mode = OffsetNormals::GlyphAverage;
    const PipelineResult s = run_pipeline(*mesh_, {average}, fonts, po);
    EXPECT_FALSE(s.items[0].build.valid_solid);
    EXPECT_EQ(s.items[0].build.offset_field, "average");
  }

  std::shared_ptr<const PipelineMesh> mesh_;
};

TEST_F(PipelineOffsetField, EngravingOnTheArmadilloMixesSmoothAndAverage) {
  expect_valid_by_a_mix(placed("Timber 154", -0.0055112414749321241,
                               {{-0.30252735323633251, 0.14200714320976707, 0.13598349059946643},
                                {-0.35103832681973773, 0.13003666698932648, 0.041888666649659477},
                                {-0.38781476081685484, 0.23820127357728904, 0.030158972141791196}}));
}

TEST_F(PipelineOffsetField, EmbossingOnTheArmadilloMixesSmoothAndAverage) {
  expect_valid_by_a_mix(placed("Elm 569", 0.023239035953372206,
                               {{0.0032057354600980637, -0.26173384263155208, -0.32950492562272932},
                                {0.020513999586304028, -0.18624300261338553, -0.18922566374142966},
                                {-0.11214772114789359, 0.0034745072467719266, -0.17540386177715617}}));
}

}  // namespace
}  // namespace geotext
