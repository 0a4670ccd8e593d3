#include "core/mesh/load_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "core/base/errors.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;

class LoadMesh : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("load_mesh"); }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) {
    fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

  // The IoError message of loading `p`; fails the test if it loads or throws anything else.
  std::string load_error(const fs::path& p) {
    try {
      load_mesh(p);
    } catch (const IoError& e) {
      return e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << p << " threw a non-IoError: " << e.what();
      return {};
    }
    ADD_FAILURE() << p << " loaded without error";
    return {};
  }

  fs::path dir_;
};

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "message: " << (text)

template <class T>
void put(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);  // tests run on little-endian hosts
}

template <class T>
void put_be(std::string& s, T v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  for (size_t i = sizeof v; i-- > 0;) s += b[i];
}

const char* kQuadObj =
    "# two triangles and a quad\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "v 2 0 0\nv 2 1 0\n"
    "vt 0 0\nvn 0 0 1\n"
    "f 1/1/1 2/1/1 3/1/1\n"
    "f 1//1 3//1 4//1\n"
    "f -5 5 6 -4\n";  // 2 5 6 3 (negative indices count back)

TEST_F(LoadMesh, ObjWithSlashesNegativeIndicesAndQuads) {
  LoadedMesh m = load_mesh(write("a.obj", kQuadObj));
  EXPECT_EQ(m.mesh.n_vertices(), 6u);
  EXPECT_EQ(m.mesh.n_faces(), 4u);
  EXPECT_EQ(m.report.triangulated_polygons, 1);
  EXPECT_EQ(m.report.dropped_faces, 0);
  EXPECT_EQ(m.report.flipped_faces, 0);
  for (auto f : m.mesh.faces()) EXPECT_GT(m.mesh.calc_face_normal(f)[2], 0.99);
}

TEST_F(LoadMesh, NonConvexPolygonIsEarClipped) {
  // A U shape: a fan from its first corner would overlap itself.
  LoadedMesh m = load_mesh(write("u.obj",
                                 "v 0 0 0\nv 3 0 0\nv 3 3 0\nv 2 3 0\nv 2 1 0\nv 1 1 0\nv 1 3 0\nv 0 3 0\n"
                                 "f 1 2 3 4 5 6 7 8\n"));
  EXPECT_EQ(m.mesh.n_faces(), 6u);
  EXPECT_EQ(m.report.degenerate_faces, 0);
  double area = 0;
  for (auto f : m.mesh.faces()) {
    EXPECT_GT(m.mesh.calc_face_normal(f)[2], 0.99);
    area += m.mesh.calc_face_area(f);
  }
  EXPECT_NEAR(area, 7.0, 1e-12);
}

TEST_F(LoadMesh, StlIsWeldedBackTogether) {
  // A tetrahedron as ascii STL: 12 facet vertices weld to 4.
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string ascii = "solid t\n";
  std::string binary(80, ' ');
  put<uint32_t>(binary, 4);
  for (auto& t : f) {
    ascii += "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 12; ++k) put<float>(binary, k < 3 ? 0.f : float(p[t[(k - 3) / 3]][(k - 3) % 3]));
    put<uint16_t>(binary, 0);
    for (int i : t)
      ascii += "vertex " + std::to_string(p[i][0]) + " " + std::to_string(p[i][1]) + " " +
               std::to_string(p[i][2]) + "\n";
    ascii += "endloop\nendfacet\n";
  }
  ascii += "endsolid t\n";
  for (const auto& [name, bytes] : {std::pair{"t.stl", ascii}, std::pair{"tb.stl", binary}}) {
    SCOPED_TRACE(name);
    LoadedMesh m = load_mesh(write(name, bytes));
    EXPECT_EQ(m.mesh.n_vertices(), 4u);
    EXPECT_EQ(m.mesh.n_faces(), 4u);
    EXPECT_EQ(m.report.welded_vertices, 8);
    for (auto h : m.mesh.halfedges()) EXPECT_FALSE(m.mesh.is_boundary(h));
  }
}

TEST_F(LoadMesh, BinarySolidHeaderIsStillBinary) {
  std::string binary = "solid but actually binary";
  binary.resize(80, ' ');
  put<uint32_t>(binary, 1);
  const float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (float v : tri) put<float>(binary, v);
  put<uint16_t>(binary, 0);
  EXPECT_EQ(load_mesh(write("s.stl", binary)).mesh.n_faces(), 1u);
}

TEST_F(LoadMesh, PlyAsciiAndBothEndiansWithOddPropertyTypes) {
  const std::string head_tail =
      "element vertex 4\nproperty float x\nproperty float y\nproperty double z\n"
      "property uchar red\nelement face 2\nproperty list int ushort vertex_indices\n"
      "property short flags\nelement extra 1\nproperty list uchar float values\nend_header\n";
  std::string ascii = "ply\nformat ascii 1.0\ncomment hi\n" + head_tail +
                      "0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n3 0 1 2 7\n3 0 2 3 -1\n2 0.5 0.25\n";
  std::string le = "ply\nformat binary_little_endian 1.0\n" + head_tail;
  std::string be = "ply\nformat binary_big_endian 1.0\n" + head_tail;
  const float xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (auto& v : xy) {
    put<float>(le, v[0]), put<float>(le, v[1]), put<double>(le, 0.0), put<uint8_t>(le, 9);
    put_be<float>(be, v[0]), put_be<float>(be, v[1]), put_be<double>(be, 0.0), put_be<uint8_t>(be, 9);
  }
  const uint16_t faces[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (auto& f : faces) {
    put<int32_t>(le, 3), put_be<int32_t>(be, 3);
    for (uint16_t i : f) put<uint16_t>(le, i), put_be<uint16_t>(be, i);
    put<int16_t>(le, 5), put_be<int16_t>(be, 5);
  }
  put<uint8_t>(le, 1), put<float>(le, 2.5f);
  put_be<uint8_t>(be, 1), put_be<float>(be, 2.5f);
  for (const auto& [name, bytes] : {std::pair{"a.ply", ascii}, std::pair{"le.ply", le}, std::pair{"be.ply", be}}) {
    SCOPED_TRACE(name);
    LoadedMesh m = load_mesh(write(name, bytes));
    ASSERT_EQ(m.mesh.n_vertices(), 4u);
    ASSERT_EQ(m.mesh.n_faces(), 2u);
    EXPECT_EQ(to_glm(m.mesh.point(Mesh::VertexHandle(2))), Vec3(1, 1, 0));
    EXPECT_GT(m.mesh.calc_face_normal(Mesh::FaceHandle(1))[2], 0.99);
  }
}

TEST_F(LoadMesh, OffWithCommentsAndColours) {
  LoadedMesh m = load_mesh(write("a.off",
                                 "OFF # header\n# a comment\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n\n0 1 0\n-1 0.5 0\n"
                                 "3 0 1 2 255 0 0\n4 0 2 3 4\n"));
  EXPECT_EQ(m.mesh.n_vertices(), 5u);
  EXPECT_EQ(m.mesh.n_faces(), 3u);
  EXPECT_EQ(m.report.triangulated_polygons, 1);
  EXPECT_EQ(m.report.dropped_faces, 0);
  EXPECT_EQ(m.report.flipped_faces, 0);
  for (auto f : m.mesh.faces()) EXPECT_GT(m.mesh.calc_face_normal(f)[2], 0.99);
}

TEST_F(LoadMesh, RepairsAreCountedNeverSilent) {
  // Triangle 2 is reversed against triangle 1; triangle 3 repeats a vertex; triangles 4-6
  // share one edge three ways.
  LoadedMesh m = load_mesh(write("r.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                 "v 5 0 0\nv 6 0 0\nv 5 1 0\nv 6 1 1\nv 6 1 -1\n"
                                 "f 1 2 3\nf 1 4 3\nf 1 1 2\n"
                                 "f 5 6 7\nf 6 5 8\nf 5 6 9\n"));
  EXPECT_EQ(m.report.flipped_faces, 1);
  EXPECT_EQ(m.report.degenerate_faces, 1);
  EXPECT_EQ(m.report.non_manifold_edges, 1);
  EXPECT_EQ(m.report.dropped_faces, 1);
  EXPECT_EQ(m.mesh.n_faces(), 4u);
  EXPECT_FALSE(m.report.warnings.empty());
  // The reversed triangle now agrees with its neighbour.
  EXPECT_GT(m.mesh.calc_face_normal(Mesh::FaceHandle(1))[2], 0.99);
}

// Six times the signed volume the mesh's faces enclose (divergence theorem).
double six_volume(const Mesh& m) {
  double v = 0;
  for (auto f : m.faces()) {
    auto it = m.cfv_iter(f);
    const auto a = m.point(*it), b = m.point(*++it), c = m.point(*++it);
    v += OpenMesh::dot(a, OpenMesh::cross(b, c));
  }
  return v;
}

// An axis-aligned cube [lo, hi]^3 as OBJ lines, faces outward unless `inward`; vertex
// numbers start after `base` earlier vertices.
std::string cube_obj(double lo, double hi, int base, bool inward) {
  std::string s;
  for (int i = 0; i < 8; ++i)
    s += "v " + std::to_string(i & 1 ? hi : lo) + " " + std::to_string(i & 2 ? hi : lo) + " " +
         std::to_string(i & 4 ? hi : lo) + "\n";
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s += "f";
    for (int k = 0; k < 4; ++k) s += " " + std::to_string(base + 1 + q[inward ? 3 - k : k]);
    s += "\n";
  }
  return s;
}

TEST_F(LoadMesh, ClosedSurfaceInsideOutIsReversed) {
  LoadedMesh out = load_mesh(write("out.obj", cube_obj(0, 1, 0, false)));
  EXPECT_FALSE(out.report.reversed_inside_out);
  EXPECT_NEAR(six_volume(out.mesh), 6.0, 1e-12);

  LoadedMesh in = load_mesh(write("in.obj", cube_obj(0, 1, 0, true)));
  EXPECT_TRUE(in.report.reversed_inside_out);
  EXPECT_EQ(in.report.flipped_faces, 0);  // consistent already, only the wrong way round
  EXPECT_NEAR(six_volume(in.mesh), 6.0, 1e-12);
  ASSERT_FALSE(in.report.warnings.empty());
  EXPECT_CONTAINS(in.report.warnings.back(), "inside out");

  // A cavity's shell faces into the cavity by itself; the whole encloses a positive volume.
  LoadedMesh cavity = load_mesh(write("cavity.obj", cube_obj(0, 3, 0, false) + cube_obj(1, 2, 8, true)));
  EXPECT_FALSE(cavity.report.reversed_inside_out);
  EXPECT_NEAR(six_volume(cavity.mesh), 6.0 * 26, 1e-9);
  LoadedMesh both_in = load_mesh(write("both.obj", cube_obj(0, 3, 0, true) + cube_obj(1, 2, 8, false)));
  EXPECT_TRUE(both_in.report.reversed_inside_out);
  EXPECT_NEAR(six_volume(both_in.mesh), 6.0 * 26, 1e-9);

  // An open surface has no inside: left as it is.
  std::string open = cube_obj(0, 1, 0, true);
  open.erase(open.rfind("f "));
  LoadedMesh o = load_mesh(write("open.obj", open));
  EXPECT_FALSE(o.report.reversed_inside_out);
  EXPECT_EQ(o.mesh.n_faces(), 10u);
}

TEST_F(LoadMesh, UnreferencedVerticesAreLeftOutAndReported) {
  LoadedMesh m = load_mesh(write("u.obj", "v 0 0 0\nv 9 9 9\nv 1 0 0\nv 0 1 0\nf 1 3 4\n"));
  EXPECT_EQ(m.mesh.n_vertices(), 3u);
  EXPECT_EQ(m.report.unreferenced_vertices, 1);
}

// ---- bad input: missing, empty, truncated or malformed files -------------------------

TEST_F(LoadMesh, MissingFileDirectoryAndEmptyFile) {
  EXPECT_CONTAINS(load_error(dir_ / "nope.obj"), "nope.obj: no such file");
  EXPECT_CONTAINS(load_error(dir_ / "nope.xyz"), "no such file");
  fs::create_directories(dir_ / "d.ply");
  EXPECT_CONTAINS(load_error(dir_ / "d.ply"), "is a directory");
  for (const char* ext : {".obj", ".ply", ".stl", ".off", ".gltf", ".glb"})
    EXPECT_CONTAINS(load_error(write(std::string("empty") + ext, "")), "empty");
  EXPECT_CONTAINS(load_error(write("a.xyz", "v 0 0 0")), "unknown mesh format");
}

TEST_F(LoadMesh, RandomBytesNeverCrash) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 20; ++trial)
    for (const char* ext : {".obj", ".ply", ".stl", ".off", ".gltf", ".glb"}) {
      std::string bytes(1 + rng() % 3000, '\0');
      for (char& c : bytes) c = static_cast<char>(rng());
      if (trial % 4 == 1) bytes = std::string("ply\nformat binary_little_endian 1.0\n") + bytes;
      if (trial % 4 == 2) bytes = std::string("solid x\n") + bytes;
      if (trial % 4 == 3) bytes = std::string("glTF") + bytes;
      std::string msg = load_error(write("r" + std::to_string(trial) + ext, bytes));
      EXPECT_CONTAINS(msg, "r" + std::to_string(trial) + ext);
    }
}

TEST_F(LoadMesh, TruncatedBinaryPlyAndStl) {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n";
  for (int i = 0; i < 9; ++i) put<float>(ply, float(i == 3 || i == 7));
  put<uint8_t>(ply, 3), put<int32_t>(ply, 0), put<int32_t>(ply, 1), put<int32_t>(ply, 2);
  EXPECT_EQ(load_mesh(write("ok.ply", ply)).mesh.n_faces(), 1u);
  for (size_t cut : {ply.size() - 1, ply.size() - 13, ply.size() - 20}) {
    SCOPED_TRACE(cut);
    EXPECT_CONTAINS(load_error(write("t.ply", ply.substr(0, cut))), "truncated");
  }
  std::string stl(80, ' ');
  put<uint32_t>(stl, 2);
  for (int i = 0; i < 12; ++i) put<float>(stl, 0.f);
  put<uint16_t>(stl, 0);
  EXPECT_CONTAINS(load_error(write("t.stl", stl)), "truncated");
  EXPECT_CONTAINS(load_error(write("t2.stl", stl.substr(0, 50))), "truncated");
}

TEST_F(LoadMesh, BogusHeaderCountsAreRefusedBeforeAllocating) {
  EXPECT_CONTAINS(load_error(write("big.ply",
                                   "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                                   "property double x\nproperty double y\nproperty double z\nend_header\n")),
                  "truncated");
  EXPECT_CONTAINS(load_error(write("big.off", "OFF\n2000000000 2000000000 0\n0 0 0\n")), "truncated");
  std::string stl(80, ' ');
  put<uint32_t>(stl, 0xffffffffu);
  EXPECT_CONTAINS(load_error(write("big.stl", stl)), "truncated");
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement face 1\n"
                    "property list uint int vertex_indices\nend_header\n";
  put<uint32_t>(ply, 0xfffffff0u);
  EXPECT_CONTAINS(load_error(write("biglist.ply", ply)), "truncated");
}

TEST_F(LoadMesh, ObjIndexOutOfRangeNamesTheLine) {
  std::string msg = load_error(write("oor.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 3\nf 1 2 7\n"));
  EXPECT_CONTAINS(msg, "oor.obj:6:");
  EXPECT_CONTAINS(msg, "vertex 7");
  EXPECT_CONTAINS(load_error(write("neg.obj", "v 0 0 0\nf -1 -2 -3\n")), "neg.obj:2:");
  EXPECT_CONTAINS(load_error(write("zero.obj", "v 0 0 0\nf 0 1 1\n")), "zero.obj:2:");
  EXPECT_CONTAINS(load_error(write("oor.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")),
                  "oor.off:6:");
  EXPECT_CONTAINS(load_error(write("oor.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                              "property float y\nproperty float z\nelement face 1\n"
                                              "property list uchar int vertex_indices\nend_header\n"
                                              "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n")),
                  "oor.ply:13:");
}

TEST_F(LoadMesh, NonFiniteCoordinates) {
  EXPECT_CONTAINS(load_error(write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")), "nan.obj:2:");
  EXPECT_CONTAINS(load_error(write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n")), "not finite");
  EXPECT_CONTAINS(load_error(write("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 -inf\n0 1 0\n3 0 1 2\n")),
                  "inf.off:4:");
  EXPECT_CONTAINS(load_error(write("nan.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                              "vertex 1 0 0\nvertex NaN 1 0\nendloop\nendfacet\nendsolid\n")),
                  "nan.stl:6:");
  std::string stl(80, ' ');
  put<uint32_t>(stl, 1);
  for (int i = 0; i < 12; ++i) put<float>(stl, i == 7 ? INFINITY : 0.f);
  put<uint16_t>(stl, 0);
  EXPECT_CONTAINS(load_error(write("inf.stl", stl)), "non-finite");
  std::string ply = "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty double x\n"
                    "property double y\nproperty double z\nend_header\n";
  put_be<double>(ply, 0), put_be<double>(ply, NAN), put_be<double>(ply, 0);
  EXPECT_CONTAINS(load_error(write("nan.ply", ply)), "non-finite");
}

TEST_F(LoadMesh, ZeroFaces) {
  EXPECT_CONTAINS(load_error(write("v.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")), "no faces");
  EXPECT_CONTAINS(load_error(write("v.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")), "no faces");
  EXPECT_CONTAINS(load_error(write("v.stl", "solid x\nendsolid x\n")), "no faces");
  EXPECT_CONTAINS(load_error(write("d.obj", "v 0 0 0\nv 1 0 0\nf 1 2 2\n")), "no usable faces");
  std::string stl(80, ' ');
  put<uint32_t>(stl, 0);
  EXPECT_CONTAINS(load_error(write("v.stl", stl)), "no faces");
}

TEST_F(LoadMesh, MalformedTextNamesTheLine) {
  EXPECT_CONTAINS(load_error(write("bad.obj", "v 0 0 0\nv 1 x 0\n")), "bad.obj:2:");
  EXPECT_CONTAINS(load_error(write("bad2.obj", "v 0 0 0\nf 1 2\n")), "bad2.obj:2:");
  EXPECT_CONTAINS(load_error(write("bad.off", "OFX\n")), "not an OFF file");
  EXPECT_CONTAINS(load_error(write("bad.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty foo x\nend_header\n")),
                  "bad.ply:4:");
  EXPECT_CONTAINS(load_error(write("bad.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendfacet\n")),
                  "bad.stl:5:");
  EXPECT_CONTAINS(load_error(write("bin.obj", std::string("v 0 0 0\n\0\1\2", 11))), "not a text OBJ");
  EXPECT_CONTAINS(load_error(write("bad.gltf", "{ not json")), "bad.gltf: not a valid glTF");
}

}  // namespace
}  // namespace geotext
