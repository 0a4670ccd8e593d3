// The offset direction field (docs/ARCHITECTURE.md, "Offset direction field") on placements
// from the reliability sweep over the shared armadillo scan that used to be refused: fields
// mixed per piece of text where no single field gives a valid solid (one glyph folds under
// the smoothed field and holds as a translation, the others need the field that follows the
// relief); the smoothed field read through its kernel beside needle faces of the scan; and a
// narrow wedge of an outline translated in places.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/patch/check_patch.h"
#include "core/project/pipeline.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

ProjectItem placed(const std::string& text, double offset, const std::vector<Vec3>& curve,
                   Mapping mapping = Mapping::Static) {
  ProjectItem it;
  it.text = text;
  it.fit = true;
  it.offset = offset;
  it.mapping = mapping;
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

  // The item's build, valid by the exact check; its field's name is returned.
  std::string expect_valid(const ProjectItem& item) {
    FontCache fonts;
    PipelineOptions po;
    po.find_max_valid_offset = false;
    const PipelineResult r = run_pipeline(*mesh_, {item}, fonts, po);
    EXPECT_EQ(r.items.size(), 1u);
    if (r.items.size() != 1) return {};
    const BuildReport& b = r.items[0].build;
    EXPECT_TRUE(b.valid_solid) << b.invalid_reason;
    EXPECT_TRUE(find_patch_intersections(mesh_->mesh, r.items[0].patch, &mesh_->query).empty());
    return b.offset_field;
  }

  void expect_valid_by_a_mix(const ProjectItem& item) {
    const std::string field = expect_valid(item);
    EXPECT_EQ(field.rfind("per piece (", 0), 0u) << field;
    FontCache fonts;
    PipelineOptions po;
    po.find_max_valid_offset = false;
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

// 't' of "delta" engraved 14 % of its em size deep on a limb: its outline passes within a
// hair of a base vertex whose needle faces carry smoothed normals 8 degrees apart over their
// short width. Interpolated linearly, the directions along that stretch differed six times
// more than the points did and the walls crossed; read through the kernel they do not.
TEST_F(PipelineOffsetField, EngravingBesideNeedleFacesOfTheScanIsValidByTheSmoothField) {
  EXPECT_EQ(expect_valid(placed("delta", -0.020693485213213628,
                                {{-0.3709922494241617, 0.13737219810790435, 0.12258630265907844},
                                 {-0.42377267281214398, 0.2785639961560567, 0.24925434092680612},
                                 {-0.40935745236555438, 0.29215688168283932, 0.15031189063848696}},
                                Mapping::Dynamic)),
            "smooth");
}

// 'm' of "maple" engraved 22 % of its em size deep: a wedge of its outline 0.3 % of the em
// wide at the base has walls 150 times taller than that; the smoothed field's variation over
// the depth makes them cross, a translation of the wedge keeps them apart.
TEST_F(PipelineOffsetField, NarrowWedgeOfAnEngravingIsTranslatedInPlaces) {
  const std::string field = expect_valid(
      placed("maple", -0.039232903458475202,
             {{0.027991306590164255, 0.0778229968074102, 0.099255769707122174},
              {0.14006233712037405, 0.2493090033531189, 0.029183000326156616},
              {0.06564575186271604, 0.32981371713325514, -0.16666493327676879}}));
  EXPECT_NE(field.find(", translated in places"), std::string::npos) << field;
}

}  // namespace
}  // namespace geotext
