// A real scan's defects under text: hand_38k.ply (the shared test meshes) has one vertex
// duplicated in place and two zero-area faces joining the copies. The loader welds them
// away (mesh_from_soup); here the mesh is built from the file's own triangles, so the defect
// stays, and short lines of text are laid across it with the pipeline: each is built without
// a NaN anywhere, or refused with a message.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "core/base/errors.h"
#include "core/font/shape_text.h"
#include "core/layout/layout_text.h"
#include "core/mesh/mesh_readers.h"
#include "core/project/pipeline.h"
#include "core/project/snap_curve_points.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The file's triangles as they are: no welding, no repair.
Mesh read_raw(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const PolygonSoup soup = read_ply(bytes, path.string());
  Mesh m;
  for (const Vec3& p : soup.points) m.add_vertex(to_om(p));
  for (size_t k = 0; k < soup.polygon_count(); ++k) {
    EXPECT_EQ(soup.starts[k + 1] - soup.starts[k], 3u);
    const long long* c = &soup.corners[soup.starts[k]];
    const auto f = m.add_face(OpenMesh::VertexHandle(static_cast<int>(c[0])),
                              OpenMesh::VertexHandle(static_cast<int>(c[1])),
                              OpenMesh::VertexHandle(static_cast<int>(c[2])));
    EXPECT_TRUE(f.is_valid()) << "face " << k;
  }
  return m;
}

TEST(PipelineDegenerateMesh, TextAcrossTheHandsCoincidentVerticesIsBuiltOrRefused) {
  const auto dir = test::test_meshes_dir();
  if (dir.empty() || !std::filesystem::exists(dir / "hand_38k.ply"))
    GTEST_SKIP() << "no hand_38k.ply in " << test::test_meshes_location();
  Mesh mesh = read_raw(dir / "hand_38k.ply");

  // Find the defect: vertices at one position, faces of zero area.
  std::map<std::array<double, 3>, int> at;
  std::vector<std::pair<int, int>> twins;
  for (int v = 0; v < static_cast<int>(mesh.n_vertices()); ++v) {
    const Vec3 p = point(mesh, v);
    const auto [it, fresh] = at.emplace(std::array<double, 3>{p.x, p.y, p.z}, v);
    if (!fresh) twins.emplace_back(it->second, v);
  }
  std::vector<int> flat;
  for (auto f : mesh.faces()) {
    const auto c = face_corners(mesh, f);
    if (glm::length(glm::cross(point(mesh, c[1]) - point(mesh, c[0]), point(mesh, c[2]) - point(mesh, c[0]))) == 0.0)
      flat.push_back(f.idx());
  }
  ASSERT_EQ(twins.size(), 1u);
  ASSERT_EQ(flat.size(), 2u);
  const Vec3 P = point(mesh, twins[0].first);
  const auto pm = make_pipeline_mesh(std::move(mesh), "hand_38k.ply (not welded)");
  const MeshGeometry& g = pm->geometry;
  for (int f : flat) EXPECT_TRUE(g.face_degenerate[f]) << "face " << f;

  // Short curves through P in the plane of the faces around it (the flat bottom of the
  // wrist, y = const), in several directions; the text is about ten local edges high.
  Vec3 n(0.0);
  for (int f : flat)
    for (int v : g.corners[f]) n += g.vertex_normals[v];
  n = glm::normalize(n);
  const Vec3 t0 = glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
  const Vec3 t1 = glm::cross(n, t0);
  FontCache fonts;
  const Font font = fonts.get("");
  int crossing = 0, built = 0, refused = 0;
  for (int k = 0; k < 8; ++k) {
    const double a = 3.14159265358979 * k / 8;
    const Vec3 along = std::cos(a) * t0 + std::sin(a) * t1;
    ProjectItem item;
    item.text = "HIH";
    item.size = 0.12;
    item.align = Align::Center;
    item.offset = k % 2 ? 0.01 : -0.01;
    for (double s : {-0.25, 0.0, 0.25}) {
      ProjectCurvePoint cp;
      cp.position = P + s * along;
      item.curve.push_back(cp);
    }
    SCOPED_TRACE("direction " + std::to_string(k));
    // Do the outlines cross the defect? Laid out as the pipeline lays them out.
    try {
      const SnapCurveResult snapped = snap_curve_points(g, pm->query, item.curve, {});
      std::vector<SurfacePoint> pts;
      for (const SnappedPoint& s : snapped.points) pts.push_back(s.point);
      const PlacementCurve curve = make_placement_curve(g, pts, {});
      const MappedText text = layout_text(g, curve, shape_text(font, item.text), layout_options(item));
      bool here = false;
      for (const MappedContour* c : text.all_contours())
        for (const SurfacePoint& p : c->path.points) {
          ASSERT_TRUE(finite(position(g, p)));
          for (int f : flat) here = here || face_contains(g, f, p);
        }
      crossing += here;
    } catch (const InputError& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
    }
    try {
      PipelineResult r = run_pipeline(*pm, {item}, fonts);
      ++built;
      for (const Vec3& v : r.patch.vertices) EXPECT_TRUE(finite(v));
      for (auto v : r.output.vertices()) ASSERT_TRUE(finite(to_glm(r.output.point(v))));
    } catch (const InputError& e) {
      ++refused;
      EXPECT_GT(std::string(e.what()).size(), 20u) << "a refusal says why";
    }
  }
  EXPECT_GT(crossing, 0) << "no text crossed the zero-area faces: the test does not test them";
  EXPECT_EQ(built + refused, 8);
  RecordProperty("built", built);
  RecordProperty("refused", refused);
  RecordProperty("crossing", crossing);
}

}  // namespace
}  // namespace geotext
