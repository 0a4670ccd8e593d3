#include "core/mesh/mesh_from_soup.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <OpenMesh/Core/System/omstream.hh>

#include "core/base/errors.h"
#include "core/mesh/build_connectivity.h"
#include "core/mesh/pair_edges.h"
#include "core/mesh/triangulate_polygon.h"

namespace geotext {
namespace {

using Tri = std::array<int, 3>;
constexpr size_t kMaxListedWarnings = 5;

struct PositionKey {
  uint64_t bits[3];
  bool operator==(const PositionKey& o) const {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = k.bits[0] * 0x9e3779b97f4a7c15ULL;
    h ^= k.bits[1] + 0x7f4a7c159e3779b9ULL + (h << 6) + (h >> 2);
    h ^= k.bits[2] + 0x94d049bb133111ebULL + (h << 6) + (h >> 2);
    return static_cast<size_t>(h ^ (h >> 31));
  }
};
PositionKey key_of(const Vec3& p) {
  PositionKey k{};
  for (int a = 0; a < 3; ++a) {
    double c = p[a] == 0.0 ? 0.0 : p[a];  // -0 and +0 are the same position
    std::memcpy(&k.bits[a], &c, sizeof c);
  }
  return k;
}

std::string where(const std::string& source, int line) {
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

void note(LoadReport& r, size_t& listed, std::string text) {
  if (listed++ < kMaxListedWarnings) r.warnings.push_back(std::move(text));
}

// Orients every edge-connected piece consistently by a search across the edges shared
// by exactly two triangles: swapped[f] for the faces to reverse, the minority of each piece.
// Returns the number reversed.
int orient_consistently(const EdgePairs& pairs, std::vector<char>& swapped) {
  if (pairs.disagreeing == 0) return 0;  // consistent as given: every piece keeps its faces
  const size_t nf = swapped.size();
  std::vector<int8_t> flip(nf, -1);  // -1 unvisited, 0 keep, 1 flip
  std::vector<int> queue, piece;
  int flipped = 0;
  for (size_t seed = 0; seed < nf; ++seed) {
    if (flip[seed] >= 0) continue;
    flip[seed] = 0;
    queue.assign(1, static_cast<int>(seed));
    piece.clear();
    int flips = 0;
    while (!queue.empty()) {
      const int f = queue.back();
      queue.pop_back();
      piece.push_back(f);
      for (int s = 0; s < 3; ++s) {
        const int o = pairs.opposite[3 * f + s];
        if (o < 0 || flip[o / 3] >= 0) continue;
        // Consistent neighbours run their shared edge opposite ways: one that runs it the
        // same way as f (both as given) flips unless f does.
        flip[o / 3] = static_cast<int8_t>(flip[f] != pairs.same_way[3 * f + s]);
        flips += flip[o / 3];
        queue.push_back(o / 3);
      }
    }
    const bool invert = 2 * flips > static_cast<int>(piece.size());
    for (int f : piece)
      if ((flip[f] == 1) != invert) {
        swapped[f] = 1;
        ++flipped;
      }
  }
  return flipped;
}

// Mutes OpenMesh's console messages ("complex edge") while we add faces: refusals are
// counted and reported through the LoadReport instead.
struct MuteOpenMesh {
  bool was = ::omerr().is_enabled();
  MuteOpenMesh() { ::omerr().disable(); }
  ~MuteOpenMesh() {
    if (was) ::omerr().enable();
  }
};

}  // namespace

LoadedMesh mesh_from_soup(const PolygonSoup& soup, const std::string& source) {
  LoadedMesh out;
  out.report = mesh_from_soup(soup, source, out.mesh);
  return out;
}

LoadReport mesh_from_soup(const PolygonSoup& soup, const std::string& source, Mesh& mesh) {
  mesh.clear();
  mesh.garbage_collection();
  LoadReport r;
  r.warnings = soup.warnings;
  const long long nv = static_cast<long long>(soup.points.size());
  for (long long i = 0; i < nv; ++i) {
    const Vec3& p = soup.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw IoError(source + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  for (size_t p = 0; p < soup.polygon_count(); ++p)
    for (size_t c = soup.starts[p]; c < soup.starts[p + 1]; ++c)
      if (soup.corners[c] < 0 || soup.corners[c] >= nv)
        throw IoError(where(source, soup.lines[p]) + ": face " + std::to_string(p) +
                      " refers to vertex " + std::to_string(soup.corners[c]) +
                      " but the file has only " + std::to_string(nv) + " vertices");
  if (soup.polygon_count() == 0) throw IoError(source + ": the file has no faces");

  // Weld: referenced vertices at exactly the same position become one, in input order.
  std::vector<char> used(nv, 0);
  for (long long c : soup.corners) used[c] = 1;
  std::vector<int> remap(nv, -1);
  std::vector<Vec3> points;
  points.reserve(nv);
  // Open addressing over one flat array: no allocation per vertex, unlike a node-based map.
  // A slot keeps the upper half of its position's hash beside the index into `points`, so a
  // probe of a free position costs one memory access (a position is compared only when its
  // tag matches), and slots are prefetched a few vertices ahead: on large models the table
  // outgrows the caches, and the weld is then as fast as memory delivers its slots.
  size_t capacity = 16;
  while (capacity < 2 * static_cast<size_t>(nv)) capacity *= 2;
  const size_t mask = capacity - 1;
  struct Slot {
    uint32_t tag;
    int index;  // into points; -1: empty
  };
  std::vector<Slot> slots(capacity, Slot{0, -1});
  const PositionHash hash;
  std::vector<size_t> hashes(nv);
  for (long long i = 0; i < nv; ++i) hashes[i] = hash(key_of(soup.points[i]));
  constexpr long long kAhead = 16;
  for (long long i = 0; i < nv; ++i) {
    if (i + kAhead < nv) __builtin_prefetch(&slots[hashes[i + kAhead] & mask]);
    if (!used[i]) {
      ++r.unreferenced_vertices;
      continue;
    }
    const PositionKey key = key_of(soup.points[i]);
    const auto tag = static_cast<uint32_t>(hashes[i] >> 32);
    size_t at = hashes[i] & mask;
    while (slots[at].index >= 0 && !(slots[at].tag == tag && key_of(points[slots[at].index]) == key))
      at = (at + 1) & mask;
    if (slots[at].index < 0) {
      slots[at] = {tag, static_cast<int>(points.size())};
      points.push_back(soup.points[i]);
    } else {
      ++r.welded_vertices;
    }
    remap[i] = slots[at].index;
  }
  if (r.unreferenced_vertices)
    r.warnings.push_back(std::to_string(r.unreferenced_vertices) +
                         " vertices are used by no face and were left out");
  if (r.welded_vertices)
    r.warnings.push_back(std::to_string(r.welded_vertices) +
                         " coincident vertices were welded");

  // Triangulate; drop repeated corners (after welding) and count what collapses.
  std::vector<Tri> tris;
  tris.reserve(soup.corners.size());
  std::vector<int> ring;
  std::vector<Vec3> ring_pos;
  size_t listed_degenerate = 0;
  for (size_t p = 0; p < soup.polygon_count(); ++p) {
    ring.clear();
    for (size_t c = soup.starts[p]; c < soup.starts[p + 1]; ++c) {
      int v = remap[soup.corners[c]];
      if (ring.empty() || ring.back() != v) ring.push_back(v);
    }
    while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    const size_t given = soup.starts[p + 1] - soup.starts[p];
    if (given > 3) ++r.triangulated_polygons;
    if (ring.size() < 3) {
      ++r.degenerate_faces;
      note(r, listed_degenerate, where(source, soup.lines[p]) + ": face " + std::to_string(p) +
                                     " has fewer than 3 distinct vertices; skipped");
      continue;
    }
    if (ring.size() == 3) {
      tris.push_back({ring[0], ring[1], ring[2]});
      continue;
    }
    ring_pos.clear();
    for (int v : ring) ring_pos.push_back(points[v]);
    for (const auto& t : triangulate_polygon(ring_pos))
      tris.push_back({ring[t[0]], ring[t[1]], ring[t[2]]});
  }
  // A triangle with a repeated vertex cannot be added; remove it, it holds no area.
  size_t kept = 0;
  for (const Tri& t : tris) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++r.degenerate_faces;
      continue;
    }
    Vec3 a = points[t[0]], b = points[t[1]], c = points[t[2]];
    double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    if (glm::length(glm::cross(b - a, c - a)) <= 1e-12 * longest * longest) {
      ++r.degenerate_faces;
      note(r, listed_degenerate, source + ": a triangle has zero area (collinear corners); kept");
    }
    tris[kept++] = t;
  }
  tris.resize(kept);
  // Each edge's sides found once: the orientation walks across them and the halfedges are
  // built from them.
  EdgePairs pairs = pair_edges(tris, static_cast<int>(points.size()));
  r.non_manifold_edges = pairs.overused_edges;
  std::vector<char> swapped(tris.size(), 0);
  r.flipped_faces = orient_consistently(pairs, swapped);
  if (r.flipped_faces)
    r.warnings.push_back(std::to_string(r.flipped_faces) +
                         " faces were reversed to match their neighbours' orientation");
  auto reversed = [&](size_t f) {
    Tri t = tris[f];
    if (swapped[f]) std::swap(t[1], t[2]);
    return t;
  };
  // A closed surface whose faces point inwards encloses a negative volume (divergence
  // theorem). Outward is what every solid format and slicer means, and what makes an emboss
  // go out of the part rather than into it; a cavity's inner shell is negative by itself but
  // the whole stays positive, so only the total decides.
  const bool closed =
      std::find(pairs.opposite.begin(), pairs.opposite.end(), -1) == pairs.opposite.end();
  if (closed && r.non_manifold_edges == 0) {
    double six_volume = 0;
    for (size_t f = 0; f < tris.size(); ++f) {
      const Tri t = reversed(f);
      six_volume += glm::dot(points[t[0]], glm::cross(points[t[1]], points[t[2]]));
    }
    if (six_volume < 0) {
      for (char& s : swapped) s = !s;
      r.reversed_inside_out = true;
      r.warnings.push_back("the surface was inside out (its faces pointed into the part, enclosing a "
                           "negative volume): every face was reversed so that they point outwards");
    }
  }
  if (r.flipped_faces || r.reversed_inside_out) {
    for (size_t f = 0; f < tris.size(); ++f)
      if (swapped[f]) std::swap(tris[f][1], tris[f][2]);
    swap_sides(pairs, swapped);
  }
  if (r.non_manifold_edges)
    r.warnings.push_back(std::to_string(r.non_manifold_edges) +
                         " edges are shared by more than two faces (non-manifold)");

  mesh.reserve(points.size(), points.size() + tris.size(), tris.size());
  for (const Vec3& p : points) mesh.add_vertex(to_om(p));
  // A manifold (every vertex one fan, every edge two faces running it opposite ways, or one)
  // is built in bulk; anything add_face would refuse or re-link goes face by face, so what is
  // dropped and counted is what add_face decides.
  if (r.non_manifold_edges > 0 || !build_connectivity(mesh, tris, pairs)) {
    MuteOpenMesh mute;
    for (const Tri& t : tris) {
      auto f = mesh.add_face(Mesh::VertexHandle(t[0]), Mesh::VertexHandle(t[1]),
                             Mesh::VertexHandle(t[2]));
      if (!f.is_valid()) ++r.dropped_faces;
    }
  }
  if (r.dropped_faces)
    r.warnings.push_back(std::to_string(r.dropped_faces) +
                         " faces were dropped: OpenMesh cannot add them without a "
                         "non-manifold edge or vertex");
  // Vertices whose every face was dropped or degenerate would be isolated points.
  bool isolated = false;
  for (auto v : mesh.vertices())
    if (mesh.is_isolated(v)) {
      mesh.delete_vertex(v, false);
      isolated = true;
    }
  if (isolated) mesh.garbage_collection();
  if (mesh.n_faces() == 0)
    throw IoError(source + ": no usable faces (" + std::to_string(r.degenerate_faces) +
                  " degenerate, " + std::to_string(r.dropped_faces) + " non-manifold)");
  return r;
}

}  // namespace geotext
