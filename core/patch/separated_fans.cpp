// The fans around vertices, each checked in one projection (see the header).
#include "core/patch/separated_fans.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

namespace geotext {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

// Fans with more triangles than this are left to the pair test (a cone's apex, a fan of
// slivers): their pairs are few among a mesh's and the walk below is quadratic in them.
constexpr int kMaxFan = 32;

// The triangle of `t` with corner `v` as its fan sees it: from spoke a to spoke b, the
// corners after v in the triangle's order.
struct Wedge {
  int a, b;
};

// Whether the wedges, all at one vertex, are one chain around it (each one's b the next one's
// a, every triangle once), in that order in `order`; `closed` when the chain comes back to
// its first wedge.
bool chain_around(const Wedge* w, int k, int* order, bool& closed) {
  int first = -1, starts = 0;
  for (int i = 0; i < k; ++i) {
    bool has_previous = false;
    for (int j = 0; j < k; ++j) {
      if (j == i) continue;
      if (w[j].a == w[i].a || w[j].b == w[i].b) return false;  // two triangles on one side of a spoke
      has_previous = has_previous || w[j].b == w[i].a;
    }
    if (!has_previous) first = i, ++starts;
  }
  if (starts > 1) return false;
  closed = starts == 0;
  if (closed) first = 0;
  int at = first;
  for (int n = 0; n < k; ++n) {
    order[n] = at;
    int next = -1;
    for (int j = 0; j < k; ++j)
      if (w[j].a == w[at].b) next = j;
    if (n + 1 == k) return closed ? next == first : next < 0;
    if (next < 0 || next == first) return false;  // the chain ends (or closes) before the last triangle
    at = next;
  }
  return false;
}

// The coordinates left when `drop` is dropped, in the cyclic order that keeps a 2D turn's
// sign that of the normal's component along the dropped axis.
K::Point_2 project(const Vec3& p, int drop) {
  return drop == 0 ? K::Point_2(p.y, p.z) : drop == 1 ? K::Point_2(p.z, p.x) : K::Point_2(p.x, p.y);
}

bool fan_separated(const std::vector<Vec3>& pos, int v, const Wedge* w, int k) {
  int order[kMaxFan];
  bool closed = false;
  if (!chain_around(w, k, order, closed)) return false;
  // The projection along the axis of the fan's summed normal (any axis would do for
  // correctness: every condition below is checked exactly).
  Vec3 n(0.0);
  for (int i = 0; i < k; ++i) n += glm::cross(pos[w[i].a] - pos[v], pos[w[i].b] - pos[v]);
  const Vec3 m = glm::abs(n);
  const int drop = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
  if (!(m[drop] > 0)) return false;
  const int sign = n[drop] > 0 ? 1 : -1;
  const K::Point_2 pv = project(pos[v], drop);
  auto turn = [&pv, sign](const K::Point_2& p, const K::Point_2& q) {
    return sign * static_cast<int>(CGAL::orientation(pv, p, q));
  };
  // The spokes in chain order: wedge i runs from spoke i to spoke i + 1 (spoke k is spoke 0
  // again on a closed fan).
  K::Point_2 spoke[kMaxFan + 1];
  for (int i = 0; i < k; ++i) spoke[i] = project(pos[w[order[i]].a], drop);
  spoke[k] = closed ? spoke[0] : project(pos[w[order[k - 1]].b], drop);
  for (int i = 0; i < k; ++i)
    if (turn(spoke[i], spoke[i + 1]) <= 0) return false;  // turned over or edge-on: not one-to-one
  // Every wedge turns less than half a circle, so the chain's turning passes (or ends on) the
  // first spoke's direction once per full turn: count the later wedges that hold it beyond
  // their start spoke, up to and including their end spoke. side[i]: spoke 0 seen from spoke i.
  int side[kMaxFan + 1];
  for (int i = 1; i <= k; ++i) side[i] = i == k && closed ? 0 : turn(spoke[i], spoke[0]);
  int passes = 0;
  for (int i = 1; i < k; ++i)
    if (side[i] > 0 && side[i + 1] <= 0) ++passes;
  return passes == (closed ? 1 : 0);
}

}  // namespace

std::vector<uint8_t> separated_fans(const std::vector<Vec3>& positions,
                                    const std::vector<std::array<int, 3>>& triangles,
                                    const std::vector<uint8_t>& usable) {
  const int V = static_cast<int>(positions.size());
  const int T = static_cast<int>(triangles.size());
  // The corners at each vertex, by a counting sort.
  std::vector<int> start(V + 1, 0);
  for (int t = 0; t < T; ++t)
    if (usable[t])
      for (int v : triangles[t]) ++start[v + 1];
  for (int v = 0; v < V; ++v) start[v + 1] += start[v];
  std::vector<int> corner(start[V]);
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int t = 0; t < T; ++t)
      if (usable[t])
        for (int k = 0; k < 3; ++k) corner[fill[triangles[t][k]]++] = 3 * t + k;
  }
  std::vector<uint8_t> out(V, 0);
  auto walk = [&](int first, int last) {
    Wedge w[kMaxFan];
    for (int v = first; v < last; ++v) {
      const int k = start[v + 1] - start[v];
      if (k < 2 || k > kMaxFan) continue;
      for (int i = 0; i < k; ++i) {
        const int c = corner[start[v] + i], t = c / 3, slot = c % 3;
        w[i] = {triangles[t][(slot + 1) % 3], triangles[t][(slot + 2) % 3]};
      }
      out[v] = fan_separated(positions, v, w, k);
    }
  };
  // Each vertex's answer is its own: found on every core, in pieces large enough that a patch
  // beside other glyph groups pays a few task spawns, and that a core left without a group of
  // its own can take a share.
  constexpr int kGrain = 512;
  tbb::parallel_for(tbb::blocked_range<int>(0, V, kGrain),
                    [&](const tbb::blocked_range<int>& r) { walk(r.begin(), r.end()); });
  return out;
}

}  // namespace geotext
