// The 3MF's parts of a built result on a closed box: embossed text beside the untouched
// base, engraved text filling the engraving, imprinted text marked on the base, text-only
// alone; the volumes add up exactly and every part is a closed, non-intersecting solid.
#include "core/project/model_parts.h"

#include <gtest/gtest.h>

#include "core/base/errors.h"
#include "core/mesh/check_topology.h"
#include "core/mesh/make_shapes.h"
#include "core/patch/check_patch.h"

namespace geotext {
namespace {

// A closed 4 x 4 x 1 box; its top face is z = 0.5 (volume 16).
std::shared_ptr<const PipelineMesh> box_mesh() {
  static auto mesh = make_pipeline_mesh(make_box({.size = {4, 4, 1}, .subdivisions = 8}), "box");
  return mesh;
}

ProjectItem item(const std::string& text, double offset) {
  ProjectItem it;
  it.text = text;
  it.size = 0.8;
  it.offset = offset;
  for (double x : {-1.6, 0.0, 1.6}) {
    ProjectCurvePoint p;
    p.position = {x, 0.0, 0.5};
    it.curve.push_back(p);
  }
  return it;
}

double volume(const Mesh& m) {
  double v = 0;
  for (auto f : m.faces()) {
    std::vector<Vec3> p;
    for (auto u : m.fv_range(f)) p.push_back(Vec3(m.point(u)[0], m.point(u)[1], m.point(u)[2]));
    v += glm::dot(p[0], glm::cross(p[1], p[2])) / 6.0;
  }
  return v;
}

void expect_valid_solid(const Mesh& m, const std::string& what) {
  SCOPED_TRACE(what);
  const TopologyCheck t = check_topology(m);
  EXPECT_TRUE(t.closed);
  EXPECT_TRUE(t.manifold);
  EXPECT_TRUE(t.oriented);
  EXPECT_TRUE(find_self_intersections(m).empty());
  EXPECT_GT(volume(m), 0);
}

PipelineResult build(const std::vector<ProjectItem>& items, bool text_parts = true) {
  FontCache fonts;
  PipelineOptions opt;
  opt.text_parts = text_parts;
  return run_pipeline(*box_mesh(), items, fonts, opt);
}

TEST(ModelParts, EmbossedTextIsARaisedPartBesideTheUntouchedBase) {
  const std::vector<ProjectItem> items = {item("LO", 0.05)};
  const PipelineResult r = build(items);
  ASSERT_TRUE(r.report.valid_solid) << r.report.invalid_reason;
  ModelParts parts;
  make_model_parts(*box_mesh(), r, items, LengthUnit::Millimeter, parts);
  ASSERT_EQ(parts.file.parts.size(), 2u);
  const ModelPart& base = parts.file.parts[0];
  const ModelPart& text = parts.file.parts[1];
  EXPECT_EQ(base.name, "base");
  EXPECT_EQ(text.name, "text");
  EXPECT_EQ(base.mesh->n_faces(), box_mesh()->mesh.n_faces());
  EXPECT_TRUE(base.marked_faces.empty());
  expect_valid_solid(*text.mesh, "text part");
  // base + raised letters = the embossed solid; the text part is the volume added.
  EXPECT_NEAR(volume(*base.mesh), 16.0, 1e-9);
  EXPECT_NEAR(volume(*text.mesh), volume(r.output) - 16.0, 1e-9);
  EXPECT_NEAR(volume(*text.mesh), r.report.items[0].volume_change, 1e-9);
  EXPECT_GT(volume(*text.mesh), 1e-3);
  const auto& meta = parts.file.metadata;
  ASSERT_FALSE(meta.empty());
  EXPECT_EQ(meta[0], std::make_pair(std::string("Title"), std::string("LO")));
  EXPECT_NE(meta[1].second.find("embossed 0.05 mm"), std::string::npos) << meta[1].second;
}

TEST(ModelParts, EngravedTextFillsTheEngravingOfTheBase) {
  const std::vector<ProjectItem> items = {item("LO", -0.05)};
  const PipelineResult r = build(items);
  ASSERT_TRUE(r.report.valid_solid) << r.report.invalid_reason;
  ModelParts parts;
  make_model_parts(*box_mesh(), r, items, LengthUnit::Inch, parts);
  ASSERT_EQ(parts.file.parts.size(), 2u);
  EXPECT_EQ(parts.file.unit, LengthUnit::Inch);
  const Mesh& base = *parts.file.parts[0].mesh;
  const Mesh& text = *parts.file.parts[1].mesh;
  EXPECT_EQ(base.n_faces(), r.output.n_faces());
  expect_valid_solid(base, "engraved base");
  expect_valid_solid(text, "inlay");
  // Exact: the inlay's walls split each quad along the engraving's diagonal, so the two fit
  // where the offset directions are not parallel (a non-planar quad split the other way
  // encloses a sliver more or less).
  EXPECT_NEAR(volume(base) + volume(text), 16.0, 1e-9 * volume(text)) << volume(base) + volume(text) - 16.0;
  EXPECT_GT(volume(text), 1e-3);
  // The engraving's floor and walls are text faces of the base.
  const auto& marks = parts.file.parts[0].marked_faces;
  EXPECT_EQ(std::count(marks.begin(), marks.end(), true),
            std::count(r.output_text_faces.begin(), r.output_text_faces.end(), true));
}

TEST(ModelParts, ImprintsStayOnTheBaseAndMixedItemsSplitBySign) {
  {
    const std::vector<ProjectItem> items = {item("LO", 0.0)};
    const PipelineResult r = build(items);
    ModelParts parts;
    make_model_parts(*box_mesh(), r, items, LengthUnit::Millimeter, parts);
    ASSERT_EQ(parts.file.parts.size(), 1u);  // no volume, no part
    const auto& marks = parts.file.parts[0].marked_faces;
    EXPECT_GT(std::count(marks.begin(), marks.end(), true), 0);
    expect_valid_solid(*parts.file.parts[0].mesh, "imprinted base");
  }
  // An engraving and an embossing: the base has the engraving only.
  ProjectItem up = item("L", 0.05), down = item("O", -0.05);
  for (auto* it : {&up, &down})
    for (auto& p : it->curve) p.position.y = it == &up ? 1.0 : -1.0;
  const std::vector<ProjectItem> items = {up, down};
  const PipelineResult r = build(items);
  ASSERT_TRUE(r.report.valid_solid) << r.report.invalid_reason;
  ModelParts parts;
  make_model_parts(*box_mesh(), r, items, LengthUnit::Millimeter, parts);
  ASSERT_EQ(parts.file.parts.size(), 2u);
  const double base = volume(*parts.file.parts[0].mesh), text = volume(*parts.file.parts[1].mesh);
  EXPECT_NEAR(base, 16.0 + r.report.items[1].volume_change, 1e-9);
  EXPECT_NEAR(text, r.report.items[0].volume_change - r.report.items[1].volume_change, 1e-4 * text);
  expect_valid_solid(*parts.file.parts[0].mesh, "base with the engraving");
  expect_valid_solid(*parts.file.parts[1].mesh, "both text solids");
}

TEST(ModelParts, TextOnlyIsOnePartAndMissingTextPartsAreAnError) {
  ProjectItem solid = item("LO", 0.05);
  solid.text_only = true;
  const PipelineResult r = build({solid});
  ModelParts parts;
  make_model_parts(*box_mesh(), r, {solid}, LengthUnit::Millimeter, parts);
  ASSERT_EQ(parts.file.parts.size(), 1u);
  EXPECT_EQ(parts.file.parts[0].name, "text");
  EXPECT_EQ(parts.file.parts[0].mesh->n_faces(), r.output.n_faces());

  const std::vector<ProjectItem> items = {item("LO", 0.05)};
  const PipelineResult plain = build(items, false);
  EXPECT_TRUE(plain.text_part.n_faces() == 0);
  EXPECT_THROW(make_model_parts(*box_mesh(), plain, items, LengthUnit::Millimeter, parts), InputError);
}

}  // namespace
}  // namespace geotext
