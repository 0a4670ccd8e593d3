// apply_patch against a plain face-by-face rebuild of the same output (the way it was first
// written), on hand-made patches whose counts are known and on a real embossed glyph.
#include "core/patch/apply_patch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

#include "core/base/errors.h"
#include "core/patch/build_text.h"
#include "core/mesh/make_shapes.h"
#include "core/mesh/mesh_info.h"
#include "tests/core/cut/contour_fixture.h"

namespace geotext {
namespace {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// The output as apply_patch's contract states it, built the slow, obvious way: base faces
// not replaced, then the patch faces, over the vertices some face uses.
Mesh reference_output(const Mesh& base, const TextPatch& patch, std::vector<bool>& text) {
  const int nb = patch.base_vertex_count;
  std::vector<uint8_t> replaced(base.n_faces(), 0);
  for (int f : patch.replaced_faces) replaced[f] = 1;
  std::vector<std::array<int, 3>> faces;
  text.clear();
  for (auto f : base.faces())
    if (!replaced[f.idx()]) faces.push_back(face_corners(base, f)), text.push_back(false);
  for (size_t i = 0; i < patch.faces.size(); ++i)
    faces.push_back(patch.faces[i]), text.push_back(patch.face_is_text.at(i) != 0);
  std::vector<int> remap(nb + patch.vertices.size(), -1);
  for (const auto& t : faces)
    for (int v : t) remap[v] = 0;
  Mesh out;
  for (size_t v = 0; v < remap.size(); ++v) {
    if (remap[v] < 0) continue;
    Vec3 p = static_cast<int>(v) < nb ? point(base, static_cast<int>(v)) : patch.vertices[v - nb];
    remap[v] = out.add_vertex(to_om(p)).idx();
  }
  for (const auto& t : faces)
    out.add_face(VertexHandle(remap[t[0]]), VertexHandle(remap[t[1]]), VertexHandle(remap[t[2]]));
  return out;
}

// Faces as oriented position triples (rotated to start at the smallest corner) with their
// text flag, sorted: equal for two meshes with the same faces in any order.
using FaceKey = std::tuple<std::array<double, 3>, std::array<double, 3>, std::array<double, 3>, bool>;
std::vector<FaceKey> face_keys(const Mesh& m, const std::vector<bool>& text) {
  std::vector<FaceKey> keys;
  for (auto f : m.faces()) {
    std::array<std::array<double, 3>, 3> c;
    auto corners = face_corners(m, f);
    for (int i = 0; i < 3; ++i) {
      Vec3 p = point(m, corners[i]);
      c[i] = {p.x, p.y, p.z};
    }
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    keys.emplace_back(c[0], c[1], c[2], text.at(f.idx()));
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

// Every halfedge link agrees with its neighbours, and nothing is left marked deleted.
void expect_consistent(const Mesh& m) {
  for (auto h : m.halfedges()) {
    ASSERT_EQ(m.next_halfedge_handle(m.prev_halfedge_handle(h)), h);
    ASSERT_EQ(m.from_vertex_handle(m.next_halfedge_handle(h)), m.to_vertex_handle(h));
    ASSERT_EQ(m.face_handle(m.next_halfedge_handle(h)), m.face_handle(h));
    ASSERT_LT(m.to_vertex_handle(h).idx(), static_cast<int>(m.n_vertices()));
  }
  for (auto f : m.faces()) {
    ASSERT_FALSE(m.status(f).deleted());
    ASSERT_EQ(m.face_handle(m.halfedge_handle(f)), f);
    ASSERT_EQ(m.valence(f), 3u);
  }
  for (auto e : m.edges()) ASSERT_FALSE(m.status(e).deleted());
  for (auto v : m.vertices()) {
    ASSERT_FALSE(m.status(v).deleted());
    ASSERT_TRUE(m.halfedge_handle(v).is_valid()) << "isolated vertex " << v.idx();
    ASSERT_EQ(m.from_vertex_handle(m.halfedge_handle(v)), v);
    int incoming = 0;
    for (auto h : m.vih_range(v)) incoming += m.to_vertex_handle(h) == v;
    ASSERT_EQ(incoming, static_cast<int>(m.valence(v)));
  }
}

// apply_patch equals the reference in counts, faces and text flags; returns its output.
Mesh expect_matches_reference(const Mesh& base, const TextPatch& patch) {
  std::vector<bool> text, ref_text;
  Mesh out = apply_patch(base, patch, &text);
  Mesh ref = reference_output(base, patch, ref_text);
  EXPECT_EQ(out.n_vertices(), ref.n_vertices());
  EXPECT_EQ(out.n_edges(), ref.n_edges());
  EXPECT_EQ(out.n_faces(), base.n_faces() - patch.replaced_faces.size() + patch.faces.size());
  EXPECT_EQ(text.size(), out.n_faces());
  EXPECT_TRUE(face_keys(out, text) == face_keys(ref, ref_text));
  expect_consistent(out);
  return out;
}

// Replaces the faces around base vertex `v` by a fan from their first corner that skips
// `v`, so `v` is no longer used; the new faces are flagged as text.
TextPatch fill_vertex_star(const Mesh& base, int v) {
  TextPatch p;
  p.base_vertex_count = static_cast<int>(base.n_vertices());
  std::vector<int> ring;  // the link of v, counter-clockwise like the faces
  for (auto h : base.voh_ccw_range(VertexHandle(v))) {
    p.replaced_faces.push_back(base.face_handle(h).idx());
    ring.push_back(base.to_vertex_handle(h).idx());
  }
  std::sort(p.replaced_faces.begin(), p.replaced_faces.end());
  for (size_t i = 1; i + 1 < ring.size(); ++i) {
    p.faces.push_back({ring[0], ring[i], ring[i + 1]});
    p.face_is_text.push_back(1);
  }
  return p;
}

// Splits face f at a new centre vertex: one face replaced by three, the middle one text.
TextPatch poke_face(const Mesh& base, int f) {
  TextPatch p;
  p.base_vertex_count = static_cast<int>(base.n_vertices());
  p.replaced_faces = {f};
  auto c = face_corners(base, FaceHandle(f));
  p.vertices.push_back((point(base, c[0]) + point(base, c[1]) + point(base, c[2])) / 3.0);
  const int m = p.base_vertex_count;
  p.faces = {{c[0], c[1], m}, {c[1], c[2], m}, {c[2], c[0], m}};
  p.face_is_text = {0, 1, 0};
  return p;
}

TEST(ApplyPatch, EmptyPatchReturnsTheBaseInItsOrder) {
  Mesh base = make_icosphere({.radius = 1, .subdivisions = 2});
  TextPatch p;
  p.base_vertex_count = static_cast<int>(base.n_vertices());
  std::vector<bool> text;
  Mesh out = apply_patch(base, p, &text);
  ASSERT_EQ(out.n_vertices(), base.n_vertices());
  ASSERT_EQ(out.n_faces(), base.n_faces());
  for (auto v : base.vertices()) EXPECT_EQ(out.point(v), base.point(v));
  for (auto f : base.faces()) EXPECT_EQ(face_corners(out, f), face_corners(base, f));
  EXPECT_EQ(std::count(text.begin(), text.end(), true), 0);
  expect_consistent(out);
}

TEST(ApplyPatch, PokedFacesKeepCountsFlagsAndClosedness) {
  Mesh base = make_icosphere({.radius = 1, .subdivisions = 1});
  const int nf = static_cast<int>(base.n_faces());
  for (int f : {0, 7, nf - 1}) {  // the last face: its slot is the one the patch refills
    SCOPED_TRACE(f);
    Mesh out = expect_matches_reference(base, poke_face(base, f));
    EXPECT_EQ(out.n_vertices(), base.n_vertices() + 1);
    EXPECT_EQ(out.n_faces(), base.n_faces() + 2);
    EXPECT_TRUE(compute_mesh_info(out).closed);
  }
}

// The removed vertex leaves a hole that the last vertex fills; with fewer patch faces than
// replaced ones, base faces from the end fill face holes too.
TEST(ApplyPatch, UnusedBaseVerticesAreDroppedAndFewerFacesCloseUp) {
  Mesh base = make_icosphere({.radius = 1, .subdivisions = 2});
  const int nv = static_cast<int>(base.n_vertices());
  for (int v : {0, 5, nv - 1}) {
    SCOPED_TRACE(v);
    TextPatch p = fill_vertex_star(base, v);
    ASSERT_LT(p.faces.size(), p.replaced_faces.size());
    std::vector<bool> text;
    Mesh out = expect_matches_reference(base, p);
    EXPECT_EQ(out.n_vertices(), base.n_vertices() - 1);
    MeshInfo info = compute_mesh_info(out);
    EXPECT_TRUE(info.closed);
    EXPECT_EQ(info.isolated_vertices, 0);
    EXPECT_EQ(info.non_manifold_vertices, 0);
    EXPECT_NEAR(info.area, compute_mesh_info(base).area, 0.1);  // one vertex star flattened
    for (auto w : out.vertices())  // v is gone, nothing else
      EXPECT_NE(out.point(w), base.point(VertexHandle(v)));
  }
}

TEST(ApplyPatch, BaseVerticesWithoutFacesAreDropped) {
  Mesh base = make_icosphere({.radius = 1, .subdivisions = 1});
  base.add_vertex({5, 5, 5});  // isolated from the start
  TextPatch p = poke_face(base, 3);
  p.vertices.push_back({7, 7, 7});  // a patch vertex no patch face uses
  Mesh out = expect_matches_reference(base, p);
  EXPECT_EQ(out.n_vertices(), base.n_vertices() - 1 + 1);
  EXPECT_EQ(compute_mesh_info(out).isolated_vertices, 0);
}

// A real emboss: the glyph 'B' on a box, with top and wall faces flagged as text.
TEST(ApplyPatch, EmbossedGlyphMatchesTheFaceByFaceRebuild) {
  Mesh box = make_box({{10, 10, 2}, 10});
  test::ContourFixture fx(box);
  fx.polygon(test::at_height(test::b_outer(), 1.0), +1);
  fx.polygon(test::at_height(test::b_hole_low(), 1.0), -1);
  fx.polygon(test::at_height(test::b_hole_high(), 1.0), -1);
  for (double d : {0.3, -0.3}) {
    SCOPED_TRACE(d);
    BuildOptions opt;
    opt.offset = d;
    BuildReport rep;
    TextPatch patch = build_text(box, fx.geom, fx.all(), opt, &rep);
    ASSERT_GT(patch.replaced_faces.size(), 0u);
    Mesh out = expect_matches_reference(box, patch);
    MeshInfo info = compute_mesh_info(out);
    EXPECT_TRUE(info.closed);
    EXPECT_EQ(info.non_manifold_vertices, 0);
    EXPECT_EQ(info.isolated_vertices, 0);
    EXPECT_EQ(static_cast<int>(out.n_faces()), rep.output_faces);

    std::vector<bool> text;
    apply_patch(box, patch, &text);
    EXPECT_EQ(std::count(text.begin(), text.end(), true),
              std::count(patch.face_is_text.begin(), patch.face_is_text.end(), 1));

    BuildOptions solo = opt;
    solo.text_only = true;
    TextPatch solid = build_text(box, fx.geom, fx.all(), solo);
    Mesh s = apply_patch(box, solid, &text);
    EXPECT_EQ(s.n_faces(), solid.faces.size());
    EXPECT_EQ(text, std::vector<bool>(solid.faces.size(), true));
    EXPECT_TRUE(compute_mesh_info(s).closed);
  }
}

// The copy made before the patch is known, with room for fewer or more elements than the
// patch brings, gives the same mesh as apply_patch, element for element, and names the
// base's vertex no face uses (the output drops it).
TEST(ApplyPatch, CopyFirstThenPatchIsTheSameMesh) {
  Mesh base = make_icosphere({.radius = 1, .subdivisions = 3});
  const int base_unused = base.add_vertex({5, 5, 5}).idx();
  TextPatch patch = fill_vertex_star(base, 17);
  const TextPatch poke = poke_face(base, 40);
  auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
  append(patch.replaced_faces, poke.replaced_faces);
  patch.vertices = poke.vertices;
  append(patch.faces, poke.faces);
  append(patch.face_is_text, poke.face_is_text);
  std::vector<bool> want_text;
  const Mesh want = apply_patch(base, patch, &want_text);
  for (size_t room : {size_t{0}, size_t{1}, size_t{100000}}) {
    SCOPED_TRACE(room);
    Mesh out;
    copy_base(base, out, room, room);
    const std::vector<int> unused = unused_vertices(base);
    EXPECT_EQ(out.n_faces(), base.n_faces());
    EXPECT_EQ(unused, std::vector<int>{base_unused});
    std::vector<bool> text;
    apply_patch_to_copy(base, patch, out, unused, &text);
    ASSERT_EQ(out.n_faces(), want.n_faces());
    ASSERT_EQ(out.n_vertices(), want.n_vertices());
    EXPECT_EQ(text, want_text);
    for (auto f : want.faces()) ASSERT_EQ(face_corners(out, f), face_corners(want, f)) << "face " << f.idx();
    for (auto v : want.vertices()) ASSERT_EQ(point(out, v.idx()), point(want, v.idx()));
    expect_consistent(out);
  }
  // Without the copy there is nothing to patch.
  Mesh empty;
  EXPECT_THROW(apply_patch_to_copy(base, patch, empty, {}), AssertionError);
}

TEST(ApplyPatch, BadPatchesAreAssertions) {
  Mesh base = make_icosphere({.radius = 1, .subdivisions = 1});
  Mesh other = make_icosphere({.radius = 1, .subdivisions = 2});
  TextPatch foreign = poke_face(other, 0);
  EXPECT_THROW(apply_patch(base, foreign), AssertionError);

  TextPatch out_of_range = poke_face(base, 0);
  out_of_range.replaced_faces = {static_cast<int>(base.n_faces())};
  EXPECT_THROW(apply_patch(base, out_of_range), AssertionError);

  TextPatch bad_vertex = poke_face(base, 0);
  bad_vertex.faces[0][2] = bad_vertex.base_vertex_count + 5;
  EXPECT_THROW(apply_patch(base, bad_vertex), AssertionError);

  // A face that duplicates a kept base face cannot be stitched; the output is left empty.
  TextPatch duplicate;
  duplicate.base_vertex_count = static_cast<int>(base.n_vertices());
  duplicate.faces = {face_corners(base, FaceHandle(4))};
  duplicate.face_is_text = {1};
  Mesh out = make_icosphere({.radius = 1, .subdivisions = 0});
  EXPECT_THROW(apply_patch(base, duplicate, out), AssertionError);
  EXPECT_EQ(out.n_faces(), 0u);
}

}  // namespace
}  // namespace geotext
