// Output checks around a text patch (see the header).
#include "core/patch/check_patch.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "core/base/errors.h"

namespace geotext {
namespace {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;

uint64_t key(int a, int b) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

double signed_volume(const Vec3& a, const Vec3& b, const Vec3& c) {
  return glm::dot(a, glm::cross(b, c)) / 6.0;
}

// --- triangle pair test -----------------------------------------------------------------

double orient2(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool segments_cross_2d(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, double eps) {
  double d1 = orient2(a, b, c), d2 = orient2(a, b, d), d3 = orient2(c, d, a), d4 = orient2(c, d, b);
  return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) &&
         ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

bool strictly_inside_2d(const Vec2& p, const Vec2 t[3], double eps) {
  double s = orient2(t[0], t[1], t[2]) > 0 ? 1 : -1;
  return s * orient2(t[0], t[1], p) > eps && s * orient2(t[1], t[2], p) > eps &&
         s * orient2(t[2], t[0], p) > eps;
}

// Segment p-q against triangle t, crossing its interior (not merely touching).
bool segment_crosses_triangle(const Vec3& p, const Vec3& q, const Vec3 t[3], double eps) {
  Vec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
  double len = glm::length(n);
  if (len <= 0) return false;
  n /= len;
  double dp = glm::dot(p - t[0], n), dq = glm::dot(q - t[0], n);
  if ((dp > -eps && dq > -eps) || (dp < eps && dq < eps)) return false;
  Vec3 x = p + (dp / (dp - dq)) * (q - p);
  for (int i = 0; i < 3; ++i) {
    Vec3 e = t[(i + 1) % 3] - t[i];
    if (glm::dot(glm::cross(e, x - t[i]), n) <= eps * glm::length(e)) return false;
  }
  return true;
}

bool coplanar_overlap(const Vec3 a[3], const Vec3 b[3], const Vec3& n, const int shared_a[3],
                      const int shared_b[3], double eps) {
  int ax = 0;
  if (std::abs(n.y) > std::abs(n[ax])) ax = 1;
  if (std::abs(n.z) > std::abs(n[ax])) ax = 2;
  auto proj = [&](const Vec3& p) { return ax == 0 ? Vec2(p.y, p.z) : ax == 1 ? Vec2(p.z, p.x) : Vec2(p.x, p.y); };
  Vec2 A[3], B[3];
  for (int i = 0; i < 3; ++i) A[i] = proj(a[i]), B[i] = proj(b[i]);
  double e2 = eps * eps;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      bool share = shared_a[i] >= 0 || shared_a[(i + 1) % 3] >= 0 || shared_b[j] >= 0 ||
                   shared_b[(j + 1) % 3] >= 0;
      if (share && (shared_a[i] == j || shared_a[i] == (j + 1) % 3 ||
                    shared_a[(i + 1) % 3] == j || shared_a[(i + 1) % 3] == (j + 1) % 3))
        continue;
      if (segments_cross_2d(A[i], A[(i + 1) % 3], B[j], B[(j + 1) % 3], e2)) return true;
    }
  for (int i = 0; i < 3; ++i) {
    if (shared_a[i] < 0 && strictly_inside_2d(A[i], B, e2)) return true;
    if (shared_b[i] < 0 && strictly_inside_2d(B[i], A, e2)) return true;
  }
  return false;
}

// True when triangles a and b (sharing the corners marked in shared_*) intersect beyond their
// shared elements.
bool triangles_intersect(const Vec3 a[3], const Vec3 b[3], const int shared_a[3],
                         const int shared_b[3], double eps) {
  int shared = 0;
  for (int i = 0; i < 3; ++i) shared += shared_a[i] >= 0;
  if (shared == 3) return false;
  Vec3 na = glm::cross(a[1] - a[0], a[2] - a[0]);
  Vec3 nb = glm::cross(b[1] - b[0], b[2] - b[0]);
  if (glm::length(na) <= 0 || glm::length(nb) <= 0) return false;
  na = glm::normalize(na);
  nb = glm::normalize(nb);
  double db[3], da[3];
  bool all_pos_b = true, all_neg_b = true, all_pos_a = true, all_neg_a = true, coplanar = true;
  for (int i = 0; i < 3; ++i) {
    db[i] = glm::dot(b[i] - a[0], na);
    da[i] = glm::dot(a[i] - b[0], nb);
    if (shared_b[i] < 0) {
      all_pos_b &= db[i] > eps;
      all_neg_b &= db[i] < -eps;
      coplanar &= std::abs(db[i]) <= eps;
    }
    if (shared_a[i] < 0) {
      all_pos_a &= da[i] > eps;
      all_neg_a &= da[i] < -eps;
    }
  }
  if (all_pos_b || all_neg_b || all_pos_a || all_neg_a) return false;
  if (coplanar) return coplanar_overlap(a, b, na, shared_a, shared_b, eps);
  // Non-coplanar: some edge of one crosses the interior of the other. Edges through a
  // shared vertex can only meet the other triangle there, except when they pierce it.
  for (int i = 0; i < 3; ++i) {
    if (segment_crosses_triangle(a[i], a[(i + 1) % 3], b, eps)) return true;
    if (segment_crosses_triangle(b[i], b[(i + 1) % 3], a, eps)) return true;
  }
  return false;
}

}  // namespace

std::vector<std::pair<int, int>> find_self_intersections(
    const std::vector<Vec3>& pos, const std::vector<std::array<int, 3>>& tris, int first_checked) {
  std::vector<std::pair<int, int>> out;
  const int n = static_cast<int>(tris.size());
  if (n < 2) return out;
  BBox all;
  double mean = 0;
  std::vector<BBox> box(n);
  for (int i = 0; i < n; ++i) {
    for (int v : tris[i]) box[i].extend(pos[v]), all.extend(pos[v]);
    mean += glm::length(box[i].extent());
  }
  mean = std::max(mean / n, 1e-12);
  const double eps = 1e-9 * std::max(all.diagonal(), 1e-12);
  // Uniform grid with cells about the mean triangle size.
  Vec3 ext = all.extent();
  auto cells = [&](double e) { return std::clamp(static_cast<int>(e / mean) + 1, 1, 256); };
  int gx = cells(ext.x), gy = cells(ext.y), gz = cells(ext.z);
  auto cell_of = [&](const Vec3& p, int axis, int g) {
    double e = ext[axis] > 0 ? (p[axis] - all.min[axis]) / ext[axis] : 0;
    return std::clamp(static_cast<int>(e * g), 0, g - 1);
  };
  std::unordered_map<uint64_t, std::vector<int>> grid;
  auto cell_key = [&](int x, int y, int z) {
    return (static_cast<uint64_t>(x) * gy + y) * static_cast<uint64_t>(gz) + z;
  };
  for (int i = 0; i < n; ++i) {
    Vec3 lo = box[i].min - Vec3(eps), hi = box[i].max + Vec3(eps);
    for (int x = cell_of(lo, 0, gx); x <= cell_of(hi, 0, gx); ++x)
      for (int y = cell_of(lo, 1, gy); y <= cell_of(hi, 1, gy); ++y)
        for (int z = cell_of(lo, 2, gz); z <= cell_of(hi, 2, gz); ++z) grid[cell_key(x, y, z)].push_back(i);
  }
  std::unordered_set<uint64_t> tested;
  for (const auto& [k, list] : grid) {
    for (size_t p = 0; p < list.size(); ++p)
      for (size_t q = p + 1; q < list.size(); ++q) {
        int i = std::min(list[p], list[q]), j = std::max(list[p], list[q]);
        if (j < first_checked) continue;
        const BBox& bi = box[i];
        const BBox& bj = box[j];
        if (bi.min.x > bj.max.x + eps || bj.min.x > bi.max.x + eps || bi.min.y > bj.max.y + eps ||
            bj.min.y > bi.max.y + eps || bi.min.z > bj.max.z + eps || bj.min.z > bi.max.z + eps)
          continue;
        if (!tested.insert(key(i, j)).second) continue;
        Vec3 A[3], B[3];
        int sa[3] = {-1, -1, -1}, sb[3] = {-1, -1, -1};
        for (int r = 0; r < 3; ++r) {
          A[r] = pos[tris[i][r]];
          B[r] = pos[tris[j][r]];
          for (int s = 0; s < 3; ++s)
            if (tris[i][r] == tris[j][s]) sa[r] = s, sb[s] = r;
        }
        if (triangles_intersect(A, B, sa, sb, eps)) out.push_back({i, j});
      }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<int, int>> find_self_intersections(const Mesh& mesh) {
  std::vector<Vec3> pos;
  for (auto v : mesh.vertices()) pos.push_back(to_glm(mesh.point(v)));
  std::vector<std::array<int, 3>> tris;
  for (auto f : mesh.faces()) tris.push_back(face_corners(mesh, f));
  return find_self_intersections(pos, tris);
}

PatchTopology check_patch_topology(const Mesh& base, const TextPatch& patch) {
  PatchTopology out;
  const int nb = patch.base_vertex_count;
  std::unordered_set<int> replaced(patch.replaced_faces.begin(), patch.replaced_faces.end());
  std::unordered_map<uint64_t, int> directed;
  std::unordered_map<int, std::vector<std::array<int, 3>>> faces_at;
  for (const auto& t : patch.faces)
    for (int k = 0; k < 3; ++k) {
      ++directed[key(t[k], t[(k + 1) % 3])];
      faces_at[t[k]].push_back({t[k], t[(k + 1) % 3], t[(k + 2) % 3]});
    }
  auto kept_face_with = [&](int a, int b) {  // a kept base face holding directed edge a -> b
    if (patch.text_only || a >= nb || b >= nb) return false;
    auto h = base.find_halfedge(VertexHandle(a), VertexHandle(b));
    return h.is_valid() && base.face_handle(h).is_valid() && !replaced.count(base.face_handle(h).idx());
  };
  auto base_boundary = [&](int a, int b) {  // base edge a -> b exists with no face on it
    if (patch.text_only || a >= nb || b >= nb) return false;
    auto h = base.find_halfedge(VertexHandle(a), VertexHandle(b));
    return h.is_valid() && !base.face_handle(h).is_valid();
  };
  for (const auto& [k, c] : directed) {
    int a = static_cast<int>(k >> 32), b = static_cast<int>(k & 0xffffffffu);
    if (c > 1 || kept_face_with(a, b)) ++out.duplicate_edges;
    auto it = directed.find(key(b, a));
    int opposite = (it == directed.end() ? 0 : it->second) + (kept_face_with(b, a) ? 1 : 0);
    if (opposite == 0 && !base_boundary(b, a)) ++out.open_edges;
  }
  // The border of the replaced region must be taken over by the patch, edge for edge.
  if (!patch.text_only) {
    for (int f : patch.replaced_faces)
      for (auto h : base.fh_range(FaceHandle(f))) {
        auto g = base.face_handle(base.opposite_halfedge_handle(h));
        if (!g.is_valid() || replaced.count(g.idx())) continue;
        int a = base.from_vertex_handle(h).idx(), b = base.to_vertex_handle(h).idx();
        if (!directed.count(key(a, b))) ++out.open_edges;
      }
  }
  // Vertex fans: the link of each patch vertex must be one chain or one cycle.
  for (const auto& [v, list] : faces_at) {
    std::vector<std::array<int, 3>> around = list;
    if (!patch.text_only && v < nb)
      for (auto f : base.vf_range(VertexHandle(v))) {
        if (replaced.count(f.idx())) continue;
        auto c = face_corners(base, f);
        int k = c[0] == v ? 0 : c[1] == v ? 1 : 2;
        around.push_back({v, c[(k + 1) % 3], c[(k + 2) % 3]});
      }
    std::unordered_map<int, int> next, in_count;
    bool ok = true;
    for (const auto& t : around) {
      if (!next.emplace(t[1], t[2]).second) ok = false;
      if (++in_count[t[2]] > 1) ok = false;
    }
    if (ok) {
      int start = around[0][1];
      for (const auto& [a, b] : next)
        if (!in_count.count(a)) start = a;
      size_t steps = 0;
      for (int x = start; next.count(x) && steps <= around.size(); x = next[x]) {
        ++steps;
        if (next[x] == start) break;
      }
      ok = steps == around.size();
    }
    if (!ok) ++out.non_manifold_vertices;
  }
  out.seamless = out.open_edges == 0 && out.duplicate_edges == 0;
  out.manifold = out.non_manifold_vertices == 0;
  return out;
}

double patch_volume_change(const Mesh& base, const TextPatch& patch) {
  const int nb = patch.base_vertex_count;
  auto pos = [&](int v) { return v < nb ? point(base, v) : patch.vertices[v - nb]; };
  double vol = 0;
  for (const auto& t : patch.faces) vol += signed_volume(pos(t[0]), pos(t[1]), pos(t[2]));
  if (!patch.text_only)
    for (int f : patch.replaced_faces) {
      auto c = face_corners(base, FaceHandle(f));
      vol -= signed_volume(point(base, c[0]), point(base, c[1]), point(base, c[2]));
    }
  return vol;
}

int count_patch_self_intersections(const Mesh& base, const TextPatch& patch,
                                   const SurfaceQuery* query) {
  const int nb = patch.base_vertex_count;
  std::vector<Vec3> pos;
  std::unordered_map<int, int> local;
  auto index = [&](int v) {
    auto [it, fresh] = local.emplace(v, static_cast<int>(pos.size()));
    if (fresh) pos.push_back(v < nb ? point(base, v) : patch.vertices[v - nb]);
    return it->second;
  };
  BBox pbox;
  for (const auto& t : patch.faces)
    for (int v : t) pbox.extend(v < nb ? point(base, v) : patch.vertices[v - nb]);
  std::vector<std::array<int, 3>> tris;
  if (!patch.text_only) {
    // Kept base faces whose box meets the patch's. A flat scan of face boxes: a deep
    // engraving can reach the far side of a thin part, which no walk over the surface finds.
    std::unordered_set<int> replaced(patch.replaced_faces.begin(), patch.replaced_faces.end());
    const double margin = 1e-9 * pbox.diagonal();
    BBox grown = pbox;
    grown.min -= Vec3(margin);
    grown.max += Vec3(margin);
    auto add = [&](int f) {
      if (replaced.count(f)) return;
      auto c = face_corners(base, FaceHandle(f));
      tris.push_back({index(c[0]), index(c[1]), index(c[2])});
    };
    if (query) {
      std::vector<int> near;
      query->faces_in_box(grown, near);
      for (int f : near) add(f);
    } else {
      for (auto f : base.faces()) {
        auto c = face_corners(base, f);
        BBox b;
        for (int v : c) b.extend(point(base, v));
        bool meets = glm::all(glm::lessThanEqual(b.min, grown.max)) &&
                     glm::all(glm::lessThanEqual(grown.min, b.max));
        if (meets) add(f.idx());
      }
    }
  }
  int first = static_cast<int>(tris.size());
  for (const auto& t : patch.faces) tris.push_back({index(t[0]), index(t[1]), index(t[2])});
  return static_cast<int>(find_self_intersections(pos, tris, first).size());
}

}  // namespace geotext
