#include "core/project/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/base/errors.h"
#include "core/mesh/make_shapes.h"
#include "tests/support/crossing_boxes.h"

namespace geotext {
namespace {

// A closed 4 x 4 x 1 box; its top face is z = 0.5.
std::shared_ptr<const PipelineMesh> box_mesh() {
  static auto mesh = make_pipeline_mesh(make_box({.size = {4, 4, 1}, .subdivisions = 8}), "box");
  return mesh;
}

// An open 4 x 4 plane in z = 0.
std::shared_ptr<const PipelineMesh> plane_mesh() {
  static auto mesh =
      make_pipeline_mesh(make_plane({.size_x = 4, .size_y = 4, .res_x = 16, .res_y = 16}), "plane");
  return mesh;
}

ProjectItem item_on_top(const std::string& text, double y, double offset) {
  ProjectItem item;
  item.text = text;
  item.size = 0.8;
  item.offset = offset;
  for (double x : {-1.6, 0.0, 1.6}) {
    ProjectCurvePoint p;
    p.position = {x, y, 0.5};
    item.curve.push_back(p);
  }
  return item;
}

std::string error_of(const PipelineMesh& mesh, const std::vector<ProjectItem>& items) {
  FontCache fonts;
  try {
    run_pipeline(mesh, items, fonts);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A vertex of the base that no face uses is found once with the mesh and dropped from every
// output, whether the copy was made beside the run or by build_output afterwards.
TEST(Pipeline, OutputsDropTheBasesUnusedVertexFoundAtLoad) {
  Mesh box = make_box({.size = {4, 4, 1}, .subdivisions = 8});
  const int stray = static_cast<int>(box.n_vertices());
  box.add_vertex(OpenMesh::Vec3d(10, 10, 10));
  const auto pm = make_pipeline_mesh(box, "box with a stray vertex");
  EXPECT_EQ(pm->unused_vertices, std::vector<int>{stray});
  FontCache fonts;
  for (bool beside : {true, false}) {
    SCOPED_TRACE(beside ? "copy beside the run" : "copy after it");
    PipelineOptions options;
    options.build_output = beside;
    PipelineResult r = run_pipeline(*pm, {item_on_top("LO", 0.0, 0.05)}, fonts, options);
    if (!beside) build_output(*pm, r);
    ASSERT_GT(r.output.n_faces(), box.n_faces());
    for (auto v : r.output.vertices()) {
      EXPECT_TRUE(r.output.halfedge_handle(v).is_valid()) << "output vertex " << v.idx() << " is unused";
      const auto p = r.output.point(v);
      EXPECT_FALSE(p[0] == 10 && p[1] == 10 && p[2] == 10) << "the stray vertex is still there";
    }
  }
}

TEST(Pipeline, EmbossEngraveImprintOnAClosedBoxStayClosed) {
  FontCache fonts;
  for (double d : {0.05, -0.05, 0.0}) {
    PipelineResult r = run_pipeline(*box_mesh(), {item_on_top("LO", 0.0, d)}, fonts);
    const Report& rep = r.report;
    SCOPED_TRACE("offset " + std::to_string(d));
    EXPECT_TRUE(rep.output.checked);
    EXPECT_TRUE(rep.output.input_closed);
    EXPECT_TRUE(rep.output.closed);
    EXPECT_TRUE(rep.output.manifold);
    EXPECT_TRUE(rep.output.oriented);
    EXPECT_EQ(rep.output.components, 1);
    // Counts agree with the patch and the output mesh.
    EXPECT_EQ(rep.counts.glyphs, 2);
    EXPECT_GE(rep.counts.contours, 3);  // L: 1, O: 2
    EXPECT_GT(rep.counts.control_points, 0);
    EXPECT_GT(rep.counts.outline_points, rep.counts.control_points / 2);
    EXPECT_GT(rep.counts.faces_cut, 0);
    EXPECT_GT(rep.counts.text_faces, 0);
    EXPECT_GT(rep.counts.boundary_vertices, 0);
    EXPECT_EQ(rep.counts.replaced_faces, static_cast<int>(r.patch.replaced_faces.size()));
    EXPECT_EQ(rep.counts.patch_faces, static_cast<int>(r.patch.faces.size()));
    EXPECT_EQ(rep.counts.output_faces, static_cast<int>(r.output.n_faces()));
    EXPECT_EQ(static_cast<int>(r.output.n_faces()),
              rep.mesh_faces - rep.counts.replaced_faces + rep.counts.patch_faces);
    ASSERT_EQ(r.output_text_faces.size(), r.output.n_faces());
    int text = 0;
    for (bool t : r.output_text_faces) text += t;
    EXPECT_GT(text, 0);
    // The curve points lay on the surface already: snapped by (almost) nothing.
    ASSERT_EQ(rep.items.size(), 1u);
    ASSERT_EQ(rep.items[0].curve_points.size(), 3u);
    for (const CurvePointReport& p : rep.items[0].curve_points) EXPECT_LT(p.distance, 1e-12);
    ASSERT_EQ(rep.items[0].glyphs.size(), 2u);
    EXPECT_EQ(rep.items[0].glyphs[0].text, "L");
    EXPECT_DOUBLE_EQ(rep.items[0].size, 0.8);
    EXPECT_GT(rep.items[0].curve_length, 3.1);
    // Volume follows the sign of the offset.
    const double dv = rep.items[0].volume_change;
    EXPECT_TRUE(d > 0 ? dv > 0 : d < 0 ? dv < 0 : std::abs(dv) < 1e-9) << dv;
    EXPECT_GE(rep.times.total_ms, rep.times.outline_mapping_ms + rep.times.text_generation_ms);
    EXPECT_GT(rep.times.text_generation_ms, 0);
  }
}

TEST(Pipeline, TextOnlyIsASeparateClosedSolid) {
  FontCache fonts;
  ProjectItem item = item_on_top("L", 0.0, 0.05);
  item.text_only = true;
  PipelineResult r = run_pipeline(*box_mesh(), {item}, fonts);
  EXPECT_TRUE(r.patch.text_only);
  EXPECT_TRUE(r.report.output.closed);
  EXPECT_TRUE(r.report.output.manifold);
  EXPECT_TRUE(r.report.output.oriented);
  EXPECT_GT(r.report.items[0].volume_change, 0);
  EXPECT_LT(r.output.n_faces(), box_mesh()->mesh.n_faces());  // the box is not in it
  for (bool t : r.output_text_faces) EXPECT_TRUE(t);
}

TEST(Pipeline, SeveralItemsMergeOnTheBase) {
  FontCache fonts;
  PipelineResult one = run_pipeline(*box_mesh(), {item_on_top("L", 1.0, 0.05)}, fonts);
  PipelineResult two = run_pipeline(*box_mesh(), {item_on_top("L", 1.0, 0.05),
                                                  item_on_top("T", -1.2, -0.05)}, fonts);
  ASSERT_EQ(two.items.size(), 2u);
  EXPECT_EQ(two.report.counts.replaced_faces,
            one.report.counts.replaced_faces + two.report.items[1].counts.replaced_faces);
  EXPECT_EQ(two.patch.faces.size(), two.items[0].patch.faces.size() + two.items[1].patch.faces.size());
  EXPECT_TRUE(two.report.output.closed);
  EXPECT_TRUE(two.report.output.manifold);
  EXPECT_TRUE(two.report.output.oriented);
  EXPECT_EQ(two.report.output.components, 1);
}

// The output's copy of the base is made beside the build, and for one item of several glyph
// groups the patch is applied to it beside the checks between the groups; either way the mesh
// is the one build_output makes afterwards from the same result, face for face.
TEST(Pipeline, OutputBuiltBesideTheRunIsTheOutputBuiltAfterIt) {
  FontCache fonts;
  const std::vector<std::vector<ProjectItem>> projects = {
      {item_on_top("Lo", 1.0, 0.05), item_on_top("T", -1.2, -0.05)}, {item_on_top("Lo T", 0.0, 0.06)}};
  for (const std::vector<ProjectItem>& items : projects) {
    SCOPED_TRACE(items.size());
    const PipelineResult beside = run_pipeline(*box_mesh(), items, fonts);
    if (items.size() == 1) {
      EXPECT_GE(beside.report.items.at(0).counts.glyph_groups, 2);
    }
    EXPECT_TRUE(beside.report.valid_solid) << beside.report.invalid_reason;
    PipelineOptions later_options;
    later_options.build_output = false;
    PipelineResult later = run_pipeline(*box_mesh(), items, fonts, later_options);
    EXPECT_EQ(later.output.n_faces(), 0u);
    build_output(*box_mesh(), later);
    ASSERT_GT(beside.output.n_faces(), box_mesh()->mesh.n_faces());
    ASSERT_EQ(beside.output.n_faces(), later.output.n_faces());
    ASSERT_EQ(beside.output.n_vertices(), later.output.n_vertices());
    EXPECT_EQ(beside.output_text_faces, later.output_text_faces);
    for (auto f : later.output.faces())
      ASSERT_EQ(face_corners(beside.output, f), face_corners(later.output, f)) << "face " << f.idx();
    for (auto v : later.output.vertices())
      ASSERT_EQ(point(beside.output, v.idx()), point(later.output, v.idx())) << "vertex " << v.idx();
    EXPECT_EQ(beside.report.counts.output_faces, static_cast<int>(later.output.n_faces()));
  }
}

TEST(Pipeline, OverlappingItemsAreRefused) {
  std::string msg = error_of(*box_mesh(), {item_on_top("L", 0.0, 0.05), item_on_top("L", 0.0, 0.05)});
  EXPECT_NE(msg.find("items[0] and items[1] overlap"), std::string::npos) << msg;
  ProjectItem solid = item_on_top("L", 1.0, 0.05);
  solid.text_only = true;
  msg = error_of(*box_mesh(), {item_on_top("L", -1.0, 0.05), solid});
  EXPECT_NE(msg.find("text_only"), std::string::npos) << msg;
}

TEST(Pipeline, BadOffsetsAreRefused) {
  ProjectItem item = item_on_top("L", 0.0, std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(error_of(*box_mesh(), {item}).find("items[0].offset must be a finite number"),
            std::string::npos);
  item.offset = 100.0;  // the box diagonal is ~5.7
  std::string msg = error_of(*box_mesh(), {item});
  EXPECT_NE(msg.find("items[0].offset 100 is larger than the mesh's bounding-box diagonal"),
            std::string::npos) << msg;
}

TEST(Pipeline, CurvePointOffTheSurfaceIsNamed) {
  ProjectItem item = item_on_top("L", 0.0, 0.05);
  item.curve[1].position.z = 3.0;  // 2.5 above the top face
  std::string msg = error_of(*box_mesh(), {item});
  EXPECT_NE(msg.find("items[0].curve[1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("from the surface"), std::string::npos) << msg;
}

// Refused whether or not the base's own check is done (with it done, a closed base skips the
// look at the region's corners).
TEST(Pipeline, TextRunningOffAnOpenBoundaryIsRefused) {
  for (bool base_known : {false, true}) {
    SCOPED_TRACE(base_known ? "the base's check done" : "a fresh mesh");
    const auto plane =
        make_pipeline_mesh(make_plane({.size_x = 4, .size_y = 4, .res_x = 16, .res_y = 16}), "plane");
    if (base_known) {
      EXPECT_FALSE(plane->base_check->result().topology.closed);
      ASSERT_TRUE(plane->base_check->ready());
    }
    ProjectItem item;
    item.text = "GeoText";
    item.size = 1.0;
    item.offset = 0.05;
    // Along the plane's edge y = -2: the glyphs stand on +N = +y, their descent and the
    // boundary face below are outside.
    for (double x : {-1.9, 1.9}) {
      ProjectCurvePoint p;
      p.position = {x, -1.95, 0};
      item.curve.push_back(p);
    }
    std::string msg = error_of(*plane, {item});
    EXPECT_NE(msg.find("boundary"), std::string::npos) << msg;
    // The message names a vertex on the edge, where it is (x and y of the plane's border).
    const std::string lead = "items[0]: the text runs onto the mesh boundary at vertex ";
    ASSERT_EQ(msg.rfind(lead, 0), 0u) << msg;
    const size_t open = msg.find(" (", lead.size()), close = msg.find(')', open);
    ASSERT_NE(close, std::string::npos) << msg;
    const std::string at = msg.substr(open + 2, close - open - 2);
    double x = 0, y = 0, z = 1;
    ASSERT_EQ(std::sscanf(at.c_str(), "%lf, %lf, %lf", &x, &y, &z), 3) << at;
    EXPECT_TRUE(std::abs(std::abs(x) - 2) < 1e-12 || std::abs(std::abs(y) - 2) < 1e-12) << at;
    EXPECT_EQ(z, 0.0);
    EXPECT_NE(msg.find("; move the curve away from the edge or make the text smaller"), std::string::npos)
        << msg;
  }
}

TEST(Pipeline, ResnapsAStaleProjectPoint) {
  FontCache fonts;
  ProjectItem item = item_on_top("L", 0.0, 0.05);
  PipelineResult first = run_pipeline(*box_mesh(), {item}, fonts);
  ProjectItem saved = with_snapped_curve(box_mesh()->geometry, item, first.items[0]);
  for (const auto& p : saved.curve) EXPECT_GE(p.face, 0);
  // Stored face/bary that fit are used as they are ...
  PipelineResult again = run_pipeline(*box_mesh(), {saved}, fonts);
  for (const auto& p : again.report.items[0].curve_points) EXPECT_FALSE(p.resnapped);
  EXPECT_EQ(again.report.counts.output_faces, first.report.counts.output_faces);
  // ... a stale face index re-snaps from the position, with a warning.
  saved.curve[0].face = (saved.curve[0].face + 100) % static_cast<int>(box_mesh()->mesh.n_faces());
  PipelineResult stale = run_pipeline(*box_mesh(), {saved}, fonts);
  EXPECT_TRUE(stale.report.items[0].curve_points[0].resnapped);
  EXPECT_EQ(stale.report.counts.output_faces, first.report.counts.output_faces);
  ASSERT_FALSE(stale.report.warnings.empty());
  EXPECT_NE(stale.report.warnings[0].find("items[0].curve[0] re-snapped"), std::string::npos)
      << stale.report.warnings[0];
}

TEST(Pipeline, ReportJsonHasThePapersColumns) {
  FontCache fonts;
  PipelineResult r = run_pipeline(*box_mesh(), {item_on_top("L", 0.0, 0.05)}, fonts);
  nlohmann::json j = to_json(r.report);
  for (const char* k : {"outline_mapping", "curve_generation", "text_generation",
                        "self_intersection", "collision", "total"})
    EXPECT_TRUE(j["times_ms"].contains(k)) << k;
  for (const char* k : {"glyphs", "control_points", "outline_points", "faces_cut", "text_faces",
                        "boundary_vertices", "output_faces"})
    EXPECT_TRUE(j["counts"].contains(k)) << k;
  EXPECT_EQ(j["counts"]["glyphs"], 1);
  EXPECT_EQ(j["output"]["closed"], true);
  EXPECT_EQ(j["items"][0]["glyphs"][0]["text"], "L");
  EXPECT_EQ(j["items"][0]["glyphs"][0]["self_intersection_shift"], 0.0);
  EXPECT_EQ(j["items"][0]["glyphs"][0]["collision_shift"], 0.0);
  EXPECT_TRUE(j["items"][0]["curve_points"][0].contains("distance"));
}

TEST(Pipeline, AValidTextOnASelfIntersectingMeshIsNotAValidSolid) {
  // The text lies on the box's top, far from the cube through its side: the text's own check
  // passes, but the output keeps the base's crossing faces.
  auto crossing = make_pipeline_mesh(test::box_with_a_cube_through_its_side(), "crossing.ply");
  const size_t base_pairs = crossing->base_check->result().intersecting.size();
  ASSERT_GT(base_pairs, 0u);
  FontCache fonts;
  for (double d : {0.05, -0.05, 0.0}) {
    SCOPED_TRACE("offset " + std::to_string(d));
    PipelineResult r = run_pipeline(*crossing, {item_on_top("LO", 0.0, d)}, fonts);
    const Report& rep = r.report;
    EXPECT_TRUE(rep.items[0].valid_solid) << rep.items[0].invalid_reason;
    EXPECT_EQ(rep.mesh_self_intersection_pairs, static_cast<int>(base_pairs));
    EXPECT_FALSE(rep.valid_solid);
    EXPECT_EQ(rep.invalid_reason.rfind("the input mesh (crossing.ply) is not a valid solid: " +
                                           std::to_string(base_pairs) + " pairs",
                                       0),
              0u)
        << rep.invalid_reason;
    EXPECT_NE(rep.invalid_reason.find("the output keeps them"), std::string::npos);
    EXPECT_EQ(to_json(rep)["mesh"]["self_intersection_pairs"], base_pairs);
  }
  // A text solid of its own holds no base face: valid, and the base is not checked for it.
  ProjectItem alone = item_on_top("LO", 0.0, 0.05);
  alone.text_only = true;
  PipelineResult r = run_pipeline(*crossing, {alone}, fonts);
  EXPECT_TRUE(r.report.valid_solid) << r.report.invalid_reason;
  EXPECT_EQ(r.report.mesh_self_intersection_pairs, -1);
  EXPECT_TRUE(to_json(r.report)["mesh"]["self_intersection_pairs"].is_null());
  // Without the base check the same emboss is valid: the item's own check saw nothing.
  PipelineOptions unchecked;
  unchecked.check_base = false;
  EXPECT_TRUE(run_pipeline(*crossing, {item_on_top("LO", 0.0, 0.05)}, fonts, unchecked)
                  .report.valid_solid);
}

TEST(Pipeline, TheBaseCheckOfAValidBoxFindsNothing) {
  FontCache fonts;
  PipelineResult r = run_pipeline(*box_mesh(), {item_on_top("L", 0.0, 0.05)}, fonts);
  EXPECT_EQ(r.report.mesh_self_intersection_pairs, 0);
  EXPECT_TRUE(r.report.valid_solid);
  EXPECT_GE(r.report.times.base_check_ms, 0.0);
  for (const std::string& w : r.report.warnings) EXPECT_EQ(w.find("open"), std::string::npos) << w;
}

TEST(Pipeline, AnOpenMeshGivesAnOpenOutputWithAWarning) {
  FontCache fonts;
  ProjectItem item = item_on_top("L", 0.0, 0.05);
  for (ProjectCurvePoint& p : item.curve) p.position.z = 0.0;
  PipelineResult r = run_pipeline(*plane_mesh(), {item}, fonts);
  EXPECT_TRUE(r.report.valid_solid) << r.report.invalid_reason;  // nothing intersects
  EXPECT_FALSE(r.report.output.closed);
  bool warned = false;
  for (const std::string& w : r.report.warnings)
    warned |= w.rfind("the input mesh is open, so the output is open too", 0) == 0;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace geotext
