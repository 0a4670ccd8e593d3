// The output check from the patch alone (check_output_local) against the whole check of the
// output mesh (check_output), figure for figure, on builds that keep, open and pierce the
// base; and the base's figures from its triangle list against its halfedges.
#include "core/project/check_output.h"

#include <gtest/gtest.h>

#include "core/mesh/check_topology.h"
#include "core/mesh/load_mesh.h"
#include "core/mesh/make_shapes.h"
#include "core/patch/apply_patch.h"
#include "core/project/pipeline.h"
#include "tests/support/crossing_boxes.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

void expect_same(const OutputCheck& a, const OutputCheck& b) {
  EXPECT_EQ(a.checked, b.checked);
  EXPECT_EQ(a.closed, b.closed);
  EXPECT_EQ(a.manifold, b.manifold);
  EXPECT_EQ(a.oriented, b.oriented);
  EXPECT_EQ(a.boundary_edges, b.boundary_edges);
  EXPECT_EQ(a.non_manifold_vertices, b.non_manifold_vertices);
  EXPECT_EQ(a.non_manifold_edges, b.non_manifold_edges);
  EXPECT_EQ(a.components, b.components);
  EXPECT_EQ(a.input_closed, b.input_closed);
  EXPECT_EQ(a.input_manifold, b.input_manifold);
}

ProjectItem item_along(const std::string& text, double size, double offset,
                       const std::vector<Vec3>& curve) {
  ProjectItem it;
  it.text = text;
  it.size = size;
  it.offset = offset;
  for (const Vec3& p : curve) {
    ProjectCurvePoint c;
    c.position = p;
    it.curve.push_back(c);
  }
  return it;
}

// Builds `items` on `mesh` and compares the two checks of the output.
void compare(const PipelineMesh& mesh, const std::vector<ProjectItem>& items, bool expect_local = true) {
  FontCache fonts;
  PipelineResult r = run_pipeline(mesh, items, fonts);
  const TopologyCheck base = check_topology(mesh.mesh);
  const auto local = check_output_local(mesh.mesh, base, r.patch);
  ASSERT_EQ(local.has_value(), expect_local);
  const OutputCheck whole = check_output(mesh.mesh, r.output);
  if (local) expect_same(*local, whole);
  expect_same(r.report.output, whole);  // what the pipeline reports
}

TEST(CheckOutputLocal, AClosedBoxEmbossedEngravedImprinted) {
  auto box = make_pipeline_mesh(make_box({.size = {4, 4, 1}, .subdivisions = 8}));
  const std::vector<Vec3> top = {{-1.6, 0, 0.5}, {0, 0, 0.5}, {1.6, 0, 0.5}};
  for (double d : {0.05, -0.05, 0.0}) {
    SCOPED_TRACE(d);
    compare(*box, {item_along("Lie", 0.8, d, top)});
  }
  // Two items, and an 'i' whose dot is a piece of its own.
  compare(*box, {item_along("ii", 0.8, 0.05, top),
                 item_along("o", 0.8, -0.05, {{-1.6, -1.2, 0.5}, {0, -1.2, 0.5}})});
}

TEST(CheckOutputLocal, AnOpenPlateAndTextBesideItsBoundary) {
  auto plane = make_pipeline_mesh(make_plane({.size_x = 4, .size_y = 4, .res_x = 16, .res_y = 16}));
  for (double y : {0.0, 1.1}) {  // mid-plate, and the letters' tops one cell from the edge y = 2
    SCOPED_TRACE(y);
    compare(*plane, {item_along("Hi", 0.8, 0.05, {{-1.2, y, 0}, {0, y, 0}, {1.2, y, 0}})});
    compare(*plane, {item_along("Hi", 0.8, 0.0, {{-1.2, y, 0}, {0, y, 0}, {1.2, y, 0}})});
  }
}

TEST(CheckOutputLocal, AnEngravingThroughAThinPlate) {
  // Deeper than the plate is thick: the walls come out of the far side. The topology is still
  // closed and manifold; both checks must say so alike.
  auto plate = make_pipeline_mesh(make_box({.size = {4, 4, 0.1}, .subdivisions = 8}));
  compare(*plate, {item_along("L", 0.8, -0.3, {{-1.6, 0, 0.05}, {0, 0, 0.05}, {1.6, 0, 0.05}})});
}

TEST(CheckOutputLocal, TwoPiecesAndASphere) {
  // The crossing boxes have two pieces; the text is on one.
  auto crossing = make_pipeline_mesh(test::box_with_a_cube_through_its_side());
  compare(*crossing, {item_along("Lie", 0.8, 0.05, {{-1.6, 0, 0.5}, {0, 0, 0.5}, {1.6, 0, 0.5}})});
  auto sphere = make_pipeline_mesh(make_icosphere({.radius = 1, .subdivisions = 4}));
  ProjectItem it = item_along("GEO", 0.4, 0.04, {{-0.6, 0, 0.8}, {0, 0, 1}, {0.6, 0, 0.8}});
  it.mapping = Mapping::Dynamic;
  compare(*sphere, {it});
}

TEST(CheckOutputLocal, TextOnlyIsLeftToTheWholeCheck) {
  auto box = make_pipeline_mesh(make_box({.size = {4, 4, 1}, .subdivisions = 8}));
  ProjectItem it = item_along("L", 0.8, 0.05, {{-1.6, 0, 0.5}, {0, 0, 0.5}, {1.6, 0, 0.5}});
  it.text_only = true;
  compare(*box, {it}, /*expect_local=*/false);
}

TEST(CheckOutputLocal, PatchesItCannotCountAreLeftToTheWholeCheck) {
  const Mesh plane = make_plane({.size_x = 2, .size_y = 2, .res_x = 4, .res_y = 4});
  const TopologyCheck base = check_topology(plane);
  // The same face put back: nothing changes.
  TextPatch same;
  same.base_vertex_count = static_cast<int>(plane.n_vertices());
  same.replaced_faces = {5};
  same.faces = {face_corners(plane, OpenMesh::FaceHandle(5))};
  const auto kept = check_output_local(plane, base, same);
  ASSERT_TRUE(kept.has_value());
  EXPECT_EQ(kept->boundary_edges, base.boundary_edges);
  EXPECT_EQ(kept->components, 1);
  expect_same(*kept, check_output(plane, apply_patch(plane, same)));
  // Faces on the plate's boundary and inside it, each split in three about its centre: the
  // boundary edges and their vertices' gaps move to the patch.
  for (int f : {0, 1, 5, 31}) {
    SCOPED_TRACE(f);
    const auto c = face_corners(plane, OpenMesh::FaceHandle(f));
    Vec3 centre(0.0);
    for (int k : c) centre += to_glm(plane.point(OpenMesh::VertexHandle(k))) / 3.0;
    TextPatch split;
    split.base_vertex_count = same.base_vertex_count;
    split.replaced_faces = {f};
    split.vertices = {centre};
    const int m = split.base_vertex_count;
    split.faces = {{c[0], c[1], m}, {c[1], c[2], m}, {c[2], c[0], m}};
    const auto local = check_output_local(plane, base, split);
    ASSERT_TRUE(local.has_value());
    expect_same(*local, check_output(plane, apply_patch(plane, split)));
    // Only one of the three: two of the face's edges now border a hole.
    TextPatch part = split;
    part.faces.resize(1);
    EXPECT_FALSE(check_output_local(plane, base, part).has_value());
  }
  // A boundary edge split by a new vertex: the patch makes new boundary edges.
  {
    OpenMesh::HalfedgeHandle b;  // a face's halfedge along the boundary
    for (auto hh : plane.halfedges())
      if (plane.is_boundary(hh)) {
        b = plane.opposite_halfedge_handle(hh);
        break;
      }
    const int f = plane.face_handle(b).idx();
    const int from = plane.from_vertex_handle(b).idx(), to = plane.to_vertex_handle(b).idx();
    const int opposite = plane.to_vertex_handle(plane.next_halfedge_handle(b)).idx();
    TextPatch split;
    split.base_vertex_count = same.base_vertex_count;
    split.replaced_faces = {f};
    split.vertices = {(to_glm(plane.point(OpenMesh::VertexHandle(from))) +
                       to_glm(plane.point(OpenMesh::VertexHandle(to)))) / 2.0};
    const int m = split.base_vertex_count;
    split.faces = {{from, m, opposite}, {m, to, opposite}};
    EXPECT_FALSE(check_output_local(plane, base, split).has_value());
    const OutputCheck whole = check_output(plane, apply_patch(plane, split));
    EXPECT_EQ(whole.boundary_edges, base.boundary_edges + 1);  // so the whole check counts it
  }
  // A face removed and nothing put in: a hole the patch does not take over.
  TextPatch hole = same;
  hole.faces.clear();
  EXPECT_FALSE(check_output_local(plane, base, hole).has_value());
  // The face put back, and a triangle floating beside it: a new piece.
  TextPatch floating = same;
  const int n = same.base_vertex_count;
  floating.vertices = {{5, 5, 0}, {6, 5, 0}, {5, 6, 0}};
  floating.faces.push_back({n, n + 1, n + 2});
  EXPECT_FALSE(check_output_local(plane, base, floating).has_value());
}

TEST(CheckOutputLocal, TheBasesFiguresFromItsTrianglesMatchItsHalfedges) {
  std::vector<Mesh> meshes = {make_box({}), make_plane({}), make_torus({}),
                              make_cylinder({.capped = false}), test::box_with_a_cube_through_its_side()};
  if (const auto dir = test::test_meshes_dir(); !dir.empty())
    for (const char* name : {"lion_statue_scan.ply", "hand_38k.ply", "fandisk.ply"})
      meshes.push_back(load_mesh(dir / name).mesh);
  for (const Mesh& m : meshes) {
    std::vector<std::array<int, 3>> tris;
    for (auto f : m.faces()) tris.push_back(face_corners(m, f));
    const TopologyCheck a = check_topology(tris, static_cast<int>(m.n_vertices())), b = check_topology(m);
    EXPECT_EQ(a.closed, b.closed);
    EXPECT_EQ(a.manifold, b.manifold);
    EXPECT_EQ(a.boundary_edges, b.boundary_edges);
    EXPECT_EQ(a.non_manifold_vertices, b.non_manifold_vertices);
    EXPECT_EQ(a.non_manifold_edges, b.non_manifold_edges);
    EXPECT_EQ(a.components, b.components);
  }
}

}  // namespace
}  // namespace geotext
