// Exact triangle-pair tests (see the header). The pair rules follow
// CGAL::Polygon_mesh_processing::self_intersections (CGAL 5.5, do_faces_intersect), here on
// shared vertex indices rather than halfedges, so a soup cut out of a mesh is judged as the
// mesh would be.
#include "core/patch/find_intersections.h"

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/base/errors.h"
#include "core/patch/separated_fans.h"

namespace geotext {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int,
                                                      CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;

// The cutoff below which the segment tree scans instead of splitting (CGAL's default is 10).
// Whole meshes (the base check) run about twice as fast at the 2000 that
// CGAL::Polygon_mesh_processing::self_intersections uses; the few thousand boxes of a glyph
// group's patch are searched in about 40 % less time at 150 than at 2000 or 10 ("GeoText" on
// the 346k-face armadillo, docs/BENCHMARKS.md).
std::ptrdiff_t cutoff_for(size_t boxes) { return boxes < 20000 ? 150 : 2000; }

struct Soup {
  std::vector<Point> points;
  const std::vector<std::array<int, 3>>* triangles;
  // Per vertex: its fan's pairs need no test (core/patch/separated_fans.h); empty: not known.
  std::vector<uint8_t> separated;
  // Per triangle: every corner's fan is separated, so any pair of it and a triangle sharing
  // a corner with it is settled (a triangle twice over is never in a separated fan).
  std::vector<uint8_t> corners_separated;
  const Point& at(int t, int k) const { return points[(*triangles)[t][k]]; }
};

Soup make_soup(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles) {
  Soup soup{{}, &triangles, {}, {}};
  soup.points.reserve(positions.size());
  for (const Vec3& p : positions) soup.points.emplace_back(p.x, p.y, p.z);
  return soup;
}

// Wedges at v, from v-a1 to v-a2 and from v-b1 to v-b2, each narrower than a half-turn, given
// the orientations in their plane of (v, a1, a2), (v, b1, b2), (v, a1, b1), (v, b1, a2),
// (v, a1, b2) and (v, b2, a2): they overlap beyond v exactly when one holds a side of the
// other (arcs shorter than half a circle overlap exactly when one holds an end of the other).
// Those six are all it needs: an orientation changes sign with the order of its last two points.
bool wedges_overlap(CGAL::Orientation a1_a2, CGAL::Orientation b1_b2, CGAL::Orientation a1_b1,
                    CGAL::Orientation b1_a2, CGAL::Orientation a1_b2, CGAL::Orientation b2_a2) {
  // Side d of the other wedge inside the wedge from p to q.
  auto inside = [](CGAL::Orientation p_q, CGAL::Orientation p_d, CGAL::Orientation d_q) {
    return (p_d == p_q || p_d == CGAL::COLLINEAR) && (d_q == p_q || d_q == CGAL::COLLINEAR);
  };
  return inside(a1_a2, a1_b1, b1_a2) || inside(a1_a2, a1_b2, b2_a2) || inside(b1_b2, -a1_b1, a1_b2) ||
         inside(b1_b2, b1_a2, -b2_a2);
}
// The same with `turn(p, q)` the orientation of (v, p, q).
template <class Turn, class P>
bool wedges_overlap(const Turn& turn, const P& a1, const P& a2, const P& b1, const P& b2) {
  return wedges_overlap(turn(a1, a2), turn(b1, b2), turn(a1, b1), turn(b1, a2), turn(a1, b2), turn(b2, a2));
}

// The points as seen along the axis in which the triangle (p, q, r) is widest: dropping that
// coordinate is exact, and so are the 2D orientations of what is left.
struct Projection {
  int drop;
  Projection(const Point& p, const Point& q, const Point& r) {
    const double ux = q.x() - p.x(), uy = q.y() - p.y(), uz = q.z() - p.z();
    const double wx = r.x() - p.x(), wy = r.y() - p.y(), wz = r.z() - p.z();
    const double nx = std::abs(uy * wz - uz * wy), ny = std::abs(uz * wx - ux * wz),
                 nz = std::abs(ux * wy - uy * wx);
    drop = nx >= ny && nx >= nz ? 0 : ny >= nz ? 1 : 2;
  }
  K::Point_2 operator()(const Point& p) const {
    return drop == 0 ? K::Point_2(p.y(), p.z()) : drop == 1 ? K::Point_2(p.z(), p.x())
                                                            : K::Point_2(p.x(), p.y());
  }
  CGAL::Orientation turn(const Point& p, const Point& q, const Point& r) const {
    return CGAL::orientation((*this)(p), (*this)(q), (*this)(r));
  }
};

// Cheap exact answers for triangles sharing a corner or an edge, before any 3D test. When the
// projection along one axis keeps both triangles non-degenerate, it is one-to-one on each, so
// a point other than the shared ones in both triangles would show as an overlap of the two
// projections beyond what they share: no overlap there means none in space. Most neighbours
// on a smooth or flat surface are settled so, on filtered 2D orientations, even where every 3D
// orientation is zero (flat CAD faces, split meshes) and CGAL's filters would fall back to
// exact arithmetic.
bool apart_in_projection_at_corner(const Point& v, const Point& a1, const Point& a2,
                                   const Point& b1, const Point& b2) {
  const Projection pr(v, a1, a2);
  // Each point projected once, each orientation computed once.
  const K::Point_2 pv = pr(v), pa1 = pr(a1), pa2 = pr(a2), pb1 = pr(b1), pb2 = pr(b2);
  auto turn = [&pv](const K::Point_2& p, const K::Point_2& q) { return CGAL::orientation(pv, p, q); };
  const auto a1_a2 = turn(pa1, pa2), b1_b2 = turn(pb1, pb2);
  if (a1_a2 == CGAL::COLLINEAR || b1_b2 == CGAL::COLLINEAR) return false;
  return !wedges_overlap(a1_a2, b1_b2, turn(pa1, pb1), turn(pb1, pa2), turn(pa1, pb2), turn(pb2, pa2));
}
bool apart_in_projection_at_edge(const Point& p, const Point& q, const Point& r, const Point& s) {
  const Projection pr(p, q, r);
  const auto side_r = pr.turn(p, q, r), side_s = pr.turn(p, q, s);
  return side_r != CGAL::COLLINEAR && side_s != CGAL::COLLINEAR && side_r != side_s;
}

// True when p, q and r lie strictly on one side of the plane through a, b and c, certain in
// double arithmetic; false when they do not or when a sign is in doubt (the exact test then
// decides). Each sign is that of orient3d's determinant, taken only beyond Shewchuk's error
// bound for it ("Adaptive precision floating-point arithmetic and fast robust geometric
// predicates", 1997, orient3d's errboundA): the same expression shape, a rounded difference
// times a difference of two products of rounded differences, three times summed, with the
// plane's minors computed once for the three points where three orientation calls would
// compute them three times.
bool beyond_plane(const Point& a, const Point& b, const Point& c, const Point& p, const Point& q,
                  const Point& r) {
  constexpr double eps = 0.5 * std::numeric_limits<double>::epsilon();  // 2^-53
  constexpr double bound_factor = (7.0 + 56.0 * eps) * eps;
  const double ux = b.x() - a.x(), uy = b.y() - a.y(), uz = b.z() - a.z();
  const double vx = c.x() - a.x(), vy = c.y() - a.y(), vz = c.z() - a.z();
  const double x1 = uy * vz, x2 = uz * vy, y1 = uz * vx, y2 = ux * vz, z1 = ux * vy, z2 = uy * vx;
  const double nx = x1 - x2, ny = y1 - y2, nz = z1 - z2;
  const double mx = std::abs(x1) + std::abs(x2), my = std::abs(y1) + std::abs(y2),
               mz = std::abs(z1) + std::abs(z2);
  int side = 0;
  for (const Point* s : {&p, &q, &r}) {
    const double wx = s->x() - a.x(), wy = s->y() - a.y(), wz = s->z() - a.z();
    const double det = wx * nx + wy * ny + wz * nz;
    const double permanent = std::abs(wx) * mx + std::abs(wy) * my + std::abs(wz) * mz;
    // Far below any mesh's scale the products could lose bits to underflow: no answer there.
    if (!(permanent > 1e-200)) return false;
    const double bound = bound_factor * permanent;
    const int sign = det > bound ? 1 : -det > bound ? -1 : 0;
    if (sign == 0 || (side != 0 && sign != side)) return false;
    side = sign;
  }
  return true;
}

// True when triangles a and b (non-degenerate) intersect beyond the corners they share.
bool pair_intersects(const Soup& soup, int a, int b) {
  const auto& ta = (*soup.triangles)[a];
  const auto& tb = (*soup.triangles)[b];
  if (!soup.corners_separated.empty() && (soup.corners_separated[a] | soup.corners_separated[b])) {
    // Most candidates are such neighbours: told apart without the slot bookkeeping below.
    const bool neighbours = (ta[0] == tb[0]) | (ta[0] == tb[1]) | (ta[0] == tb[2]) | (ta[1] == tb[0]) |
                            (ta[1] == tb[1]) | (ta[1] == tb[2]) | (ta[2] == tb[0]) | (ta[2] == tb[1]) |
                            (ta[2] == tb[2]);
    if (neighbours) return false;
  }
  int shared = 0, ia = -1, ib = -1;  // ia / ib: the slot of one shared corner in a / b
  int shared_a[2] = {-1, -1};        // slots in a of the shared corners (first two)
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ta[i] == tb[j]) {
        if (shared < 2) shared_a[shared] = i;
        ++shared;
        ia = i, ib = j;
      }
  if (shared == 3) return true;  // the same triangle twice (either orientation): they overlap
  if (!soup.separated.empty() && shared > 0) {
    // Both lie in the fan around each corner they share: one shown apart settles the pair.
    const bool apart = shared == 1 ? soup.separated[ta[ia]]
                                   : soup.separated[ta[shared_a[0]]] || soup.separated[ta[shared_a[1]]];
    if (apart) return false;
  }
  if (shared == 2) {
    // Shared edge p-q; r and s are the corners opposite it in a and b. They overlap only
    // when the four points are coplanar and r, s lie on the same side of p-q.
    const int r_slot = 3 - shared_a[0] - shared_a[1];
    const Point& p = soup.at(a, shared_a[0]);
    const Point& q = soup.at(a, shared_a[1]);
    const Point& r = soup.at(a, r_slot);
    const Point* s = nullptr;
    for (int j = 0; j < 3; ++j)
      if (tb[j] != ta[shared_a[0]] && tb[j] != ta[shared_a[1]]) s = &soup.at(b, j);
    if (apart_in_projection_at_edge(p, q, r, *s)) return false;
    return CGAL::coplanar(p, q, r, *s) && CGAL::coplanar_orientation(p, q, r, *s) == CGAL::POSITIVE;
  }
  if (shared == 1) {
    const Point& v = soup.at(a, ia);
    const Point &a1 = soup.at(a, (ia + 1) % 3), &a2 = soup.at(a, (ia + 2) % 3);
    const Point &b1 = soup.at(b, (ib + 1) % 3), &b2 = soup.at(b, (ib + 2) % 3);
    if (apart_in_projection_at_corner(v, a1, a2, b1, b2)) return false;
    // One plane through v with the other triangle's two free corners strictly on one side:
    // the triangles meet at v alone.
    const auto o1 = CGAL::orientation(v, a1, a2, b1), o2 = CGAL::orientation(v, a1, a2, b2);
    if (o1 == o2 && o1 != CGAL::COPLANAR) return false;
    if (o1 == CGAL::COPLANAR && o2 == CGAL::COPLANAR) {
      // Coplanar: each triangle is its wedge at v near v and lies inside it.
      auto turn = [&v](const Point& p, const Point& q) { return CGAL::coplanar_orientation(v, p, q); };
      return wedges_overlap(turn, a1, a2, b1, b2);
    }
    const auto o3 = CGAL::orientation(v, b1, b2, a1), o4 = CGAL::orientation(v, b1, b2, a2);
    if (o3 == o4 && o3 != CGAL::COPLANAR) return false;
  }
  if (shared == 0) {
    // Most pairs that share no corner are neighbours' neighbours on one smooth sheet: each
    // wholly on one side of the other's plane.
    const Point &a0 = soup.at(a, 0), &a1 = soup.at(a, 1), &a2 = soup.at(a, 2);
    const Point &b0 = soup.at(b, 0), &b1 = soup.at(b, 1), &b2 = soup.at(b, 2);
    if (beyond_plane(a0, a1, a2, b0, b1, b2) || beyond_plane(b0, b1, b2, a0, a1, a2)) return false;
  }
  const K::Triangle_3 A(soup.at(a, 0), soup.at(a, 1), soup.at(a, 2));
  const K::Triangle_3 B(soup.at(b, 0), soup.at(b, 1), soup.at(b, 2));
  if (shared == 1) {
    // Beyond the shared corner, the intersection reaches the edge opposite it in a or in b.
    const K::Segment_3 opposite_a(soup.at(a, (ia + 1) % 3), soup.at(a, (ia + 2) % 3));
    const K::Segment_3 opposite_b(soup.at(b, (ib + 1) % 3), soup.at(b, (ib + 2) % 3));
    return CGAL::do_intersect(A, opposite_b) || CGAL::do_intersect(B, opposite_a);
  }
  return CGAL::do_intersect(A, B);
}

using PairList = std::vector<std::pair<int, int>>;

// A candidate pair's test, for a search whose pieces keep their own lists: appends the pair
// (a, b), a <= b, to `out` when `tested(a, b)` lets it through and it intersects; every 4096
// candidates (counted in `candidates`) it looks at *cancel.
auto every_pair = [](int, int) { return true; };
template <class Tested = decltype(every_pair)>
auto collector(const Soup& soup, const std::atomic<bool>* cancel, Tested tested = every_pair) {
  return [&soup, cancel, tested](const Box* x, const Box* y, PairList& out, size_t& candidates) {
    if ((++candidates & 0xfff) == 0) throw_if_cancelled(cancel);
    const int a = std::min(x->info(), y->info()), b = std::max(x->info(), y->info());
    if (tested(a, b) && pair_intersects(soup, a, b)) out.push_back({a, b});
  };
}
// The same bound to one list, as CGAL's box searches call it.
template <class Tested = decltype(every_pair)>
auto collect_into(const Soup& soup, const std::atomic<bool>* cancel, PairList& out,
                  size_t& candidates, Tested tested = every_pair) {
  return [collect = collector(soup, cancel, tested), &out, &candidates](const Box* x, const Box* y) {
    collect(x, y, out, candidates);
  };
}

// Sort and sweep: the boxes sorted by their low end along the axis in which the set is
// widest, each compared with the boxes whose low end lies in its own span there. On a
// patch and its context (a piece of surface, its boxes a few edges long) that is a few
// dozen comparisons per box, in flat arrays and without branches: the largest glyph group
// of "GeoText" on the 346k-face armadillo (2,083 boxes) takes ~0.3 ms against ~0.85 for
// CGAL's segment tree (docs/BENCHMARKS.md). Whole meshes would compare far more (a slab
// across the mesh per box): when the comparisons would pass kMaxSweepPerBox per box, or a
// coordinate is not finite, nothing is reported and false returned, for the tree instead
// (which also takes every set of kSplitAt boxes or more).
// Every pair whose closed boxes meet is reported once, as the tree reports it (with some a
// float's rounding apart, see Across), but for the pairs pair_intersects settles first
// without looking at a point (two triangles sharing a corner, one of them with every
// corner's fan separated): with `soup`'s fans known, those are passed over here, from
// arrays in the sweep's own order, and never reported. They are about two in three of a
// patch's candidates (each face's box meets those of its neighbours around all three
// corners), and the call, the two triangles' lookups and their flags cost more than the
// comparisons.
constexpr size_t kMaxSweepPerBox = 256;

// A box's extents across the sweep's axis, in floats stored as (low u, -high u, low w,
// -high w): a box meets box i's when each of its four is at most i's (high u, -low u, high w,
// -low w), one four-wide comparison. Rounding to float keeps the order of any two values, so
// boxes whose doubles meet still meet; boxes a rounding apart may meet too, which the exact
// pair test then finds apart: the pairs found are the same.
struct alignas(16) Across {
  float v[4];
};
Across across_extents(double u0, double u1, double w0, double w1) {
  return {{static_cast<float>(u0), -static_cast<float>(u1), static_cast<float>(w0), -static_cast<float>(w1)}};
}
// What the others' Across must not exceed to meet box a.
Across reach_of(const Across& a) { return {{-a.v[1], -a.v[0], -a.v[3], -a.v[2]}}; }
int within(const Across& b, const Across& reach) {
#if defined(__SSE2__)
  return _mm_movemask_ps(_mm_cmple_ps(_mm_load_ps(b.v), _mm_load_ps(reach.v))) == 0xF;
#else
  return (b.v[0] <= reach.v[0]) & (b.v[1] <= reach.v[1]) & (b.v[2] <= reach.v[2]) & (b.v[3] <= reach.v[3]);
#endif
}

template <class Collect>
bool sweep_pairs(std::vector<const Box*>& boxes, PairList& out, Collect collect, const Soup* soup = nullptr) {
  const size_t n = boxes.size();
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const Box* b : boxes)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], b->min_coord(d)), hi[d] = std::max(hi[d], b->max_coord(d));
  for (int d = 0; d < 3; ++d)
    if (!std::isfinite(lo[d]) || !std::isfinite(hi[d])) return n < 2;
  const int axis = hi[0] - lo[0] >= hi[1] - lo[1] && hi[0] - lo[0] >= hi[2] - lo[2] ? 0
                   : hi[1] - lo[1] >= hi[2] - lo[2]                                 ? 1
                                                                                    : 2;
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  std::sort(boxes.begin(), boxes.end(),
            [axis](const Box* a, const Box* b) { return a->min_coord(axis) < b->min_coord(axis); });
  std::vector<double> low(n), high(n);
  std::vector<Across> across(n);
  for (size_t i = 0; i < n; ++i) {
    const Box* b = boxes[i];
    low[i] = b->min_coord(axis), high[i] = b->max_coord(axis);
    across[i] = across_extents(b->min_coord(u), b->max_coord(u), b->min_coord(w), b->max_coord(w));
  }
  std::vector<uint32_t> end(n);
  size_t comparisons = 0;
  for (size_t i = 0; i < n; ++i) {
    end[i] = static_cast<uint32_t>(std::upper_bound(low.begin() + i + 1, low.end(), high[i]) - low.begin());
    comparisons += end[i] - i - 1;
  }
  if (comparisons > kMaxSweepPerBox * n) return false;
  const bool settle_neighbours = soup && !soup->corners_separated.empty();
  std::vector<std::array<int, 3>> corners(settle_neighbours ? n : 0);
  std::vector<uint8_t> separated(settle_neighbours ? n : 0);
  if (settle_neighbours)
    for (size_t i = 0; i < n; ++i) {
      corners[i] = (*soup->triangles)[boxes[i]->info()];
      separated[i] = soup->corners_separated[boxes[i]->info()];
    }
  // Each box's pairs with the boxes after it are its own: the boxes are taken in pieces on
  // every core (one piece after another where the other cores are busy), and the pieces'
  // pairs joined in order, as one loop over the boxes would find them.
  constexpr size_t kBoxesPerPiece = 128;
  const size_t pieces = (n + kBoxesPerPiece - 1) / kBoxesPerPiece;
  std::vector<PairList> found(pieces);
  tbb::parallel_for(size_t{0}, pieces, [&](size_t piece) {
    std::vector<uint32_t> hit(n);
    size_t candidates = 0;
    for (size_t i = piece * kBoxesPerPiece; i < std::min(n, (piece + 1) * kBoxesPerPiece); ++i) {
      const Across bound = reach_of(across[i]);
      size_t k = 0;
      for (uint32_t j = static_cast<uint32_t>(i + 1); j < end[i]; ++j) {
        hit[k] = j;  // kept when it meets box i
        k += within(across[j], bound);
      }
      if (settle_neighbours) {
        const std::array<int, 3> t = corners[i];
        const bool here = separated[i];
        size_t kept = 0;
        for (size_t m = 0; m < k; ++m) {
          const uint32_t j = hit[m];
          const std::array<int, 3>& o = corners[j];
          const bool neighbours = (t[0] == o[0]) | (t[0] == o[1]) | (t[0] == o[2]) | (t[1] == o[0]) |
                                  (t[1] == o[1]) | (t[1] == o[2]) | (t[2] == o[0]) | (t[2] == o[1]) |
                                  (t[2] == o[2]);
          hit[kept] = j;
          kept += !((here | separated[j]) & neighbours);
        }
        k = kept;
      }
      for (size_t m = 0; m < k; ++m) collect(boxes[i], boxes[hit[m]], found[piece], candidates);
    }
  });
  for (const PairList& f : found) out.insert(out.end(), f.begin(), f.end());
  return true;
}

// Fewer boxes than this are searched in one piece, a mesh's or a patch's alone; a patch and
// its context with at least kSplitPatchAt are cut once when asked (find_intersections' `cut`).
constexpr size_t kSplitAt = 20000;
constexpr size_t kSplitPatchAt = 500;

// The pairs of `tested` between a box of `left` and one of `right`: by the sorted sweep over
// both together, each pair of one side passed over (the boxes that reach over a cut are a
// thin slab, which the sweep takes along its length), or by CGAL's bipartite segment tree
// when the sweep declines.
template <class Tested>
void find_pairs_across(std::vector<const Box*>& left, std::vector<const Box*>& right,
                       const Soup& soup, const std::atomic<bool>* cancel, PairList& out, Tested tested) {
  size_t candidates = 0;
  std::vector<uint8_t> on_left(soup.triangles->size(), 0);
  for (const Box* b : left) on_left[b->info()] = 1;
  std::vector<const Box*> both(left);
  both.insert(both.end(), right.begin(), right.end());
  const auto apart = [&on_left, tested](int a, int b) { return on_left[a] != on_left[b] && tested(a, b); };
  if (both.size() < kSplitAt && sweep_pairs(both, out, collector(soup, cancel, apart), &soup))
    return;  // the sweep reports nothing when it declines
  CGAL::box_intersection_d(left.begin(), left.end(), right.begin(), right.end(),
                           collect_into(soup, cancel, out, candidates, tested),
                           cutoff_for(left.size() + right.size()));
}

double centre_x(const Box* b) { return 0.5 * (b->min_coord(0) + b->max_coord(0)); }

// The intersecting pairs among `boxes` (in any order; reordered here). A large set is cut at
// the median of the boxes' x centres: the two halves are searched side by side on oneTBB
// (each cut again, `depth` times in all), and the pairs across the cut among the boxes that
// reach over it, which are the only ones that can meet the other half. Every pair is found
// in exactly one of the three searches, so the pairs are those of one search of all the
// boxes, whatever the thread count.
// Only pairs `tested(a, b)` lets through are tested; sets of fewer than `split_at` boxes
// are not cut.
template <class Tested = decltype(every_pair)>
void find_pairs(std::vector<const Box*>& boxes, const Soup& soup, const std::atomic<bool>* cancel,
                int depth, PairList& out, Tested tested = every_pair, size_t split_at = kSplitAt) {
  if (depth == 0 || boxes.size() < split_at) {
    size_t candidates = 0;
    if (boxes.size() >= kSplitAt || !sweep_pairs(boxes, out, collector(soup, cancel, tested), &soup))
      CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), collect_into(soup, cancel, out, candidates, tested),
                                    cutoff_for(boxes.size()));
    return;
  }
  const auto mid = boxes.begin() + static_cast<std::ptrdiff_t>(boxes.size() / 2);
  std::nth_element(boxes.begin(), mid, boxes.end(),
                   [](const Box* a, const Box* b) { return centre_x(a) < centre_x(b); });
  std::vector<const Box*> left(boxes.begin(), mid), right(mid, boxes.end());
  double left_reach = -HUGE_VAL, right_reach = HUGE_VAL;
  for (const Box* b : left) left_reach = std::max(left_reach, b->max_coord(0));
  for (const Box* b : right) right_reach = std::min(right_reach, b->min_coord(0));
  std::vector<const Box*> left_over, right_over;  // boxes that can meet the other half
  for (const Box* b : left)
    if (b->max_coord(0) >= right_reach) left_over.push_back(b);
  for (const Box* b : right)
    if (b->min_coord(0) <= left_reach) right_over.push_back(b);
  PairList left_pairs, right_pairs, across;
  tbb::parallel_invoke([&] { find_pairs(left, soup, cancel, depth - 1, left_pairs, tested, split_at); },
                       [&] { find_pairs(right, soup, cancel, depth - 1, right_pairs, tested, split_at); },
                       [&] {
                         if (left_over.empty() || right_over.empty()) return;
                         find_pairs_across(left_over, right_over, soup, cancel, across, tested);
                       });
  for (const PairList* part : {&left_pairs, &right_pairs, &across})
    out.insert(out.end(), part->begin(), part->end());
}

// Cuts enough for every core to have a piece and some to spare: 4 pieces on 2 cores.
int split_depth() {
  const int threads = tbb::this_task_arena::max_concurrency();
  int depth = 0;
  while (threads > 1 && (1 << depth) < 2 * threads) ++depth;
  return depth;
}

}  // namespace

std::vector<std::pair<int, int>> find_intersections(const std::vector<Vec3>& positions,
                                                    const std::vector<std::array<int, 3>>& triangles,
                                                    int first_tested,
                                                    const std::atomic<bool>* cancel, bool cut) {
  std::vector<std::pair<int, int>> out;
  Soup soup = make_soup(positions, triangles);
  const int n = static_cast<int>(triangles.size());
  first_tested = std::clamp(first_tested, 0, n);

  std::vector<Box> context, tested;
  context.reserve(first_tested);
  tested.reserve(n - first_tested);
  std::vector<uint8_t> usable(n, 0);
  for (int i = 0; i < n; ++i) {
    const Point &p = soup.at(i, 0), &q = soup.at(i, 1), &r = soup.at(i, 2);
    if (CGAL::collinear(p, q, r)) {
      if (i >= first_tested) out.push_back({i, i});
      continue;
    }
    usable[i] = 1;
    (i < first_tested ? context : tested).push_back(Box(p.bbox() + q.bbox() + r.bbox(), i));
  }
  // Most candidate pairs are neighbours around a vertex: settled per vertex first.
  soup.separated = separated_fans(positions, triangles, usable);
  soup.corners_separated.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto& t = triangles[i];
    soup.corners_separated[i] = soup.separated[t[0]] & soup.separated[t[1]] & soup.separated[t[2]];
  }
  std::vector<const Box*> context_ptr, tested_ptr;
  for (const Box& b : context) context_ptr.push_back(&b);
  for (const Box& b : tested) tested_ptr.push_back(&b);

  const bool together = !context_ptr.empty() && tested_ptr.size() + context_ptr.size() < kSplitAt;
  if (together) {
    // A patch and its context: one search of all their boxes (cut once when large), which
    // costs less than one of the tested boxes and another of them against the context;
    // context pairs are passed over.
    tested_ptr.insert(tested_ptr.end(), context_ptr.begin(), context_ptr.end());
    const auto one_tested = [first_tested](int, int b) { return b >= first_tested; };
    find_pairs(tested_ptr, soup, cancel, cut && split_depth() > 0 ? 1 : 0, out, one_tested, kSplitPatchAt);
  } else {
    find_pairs(tested_ptr, soup, cancel, split_depth(), out);
  }
  if (!together && !context_ptr.empty() && !tested_ptr.empty()) {
    size_t candidates = 0;
    CGAL::box_intersection_d(tested_ptr.begin(), tested_ptr.end(), context_ptr.begin(),
                             context_ptr.end(), collect_into(soup, cancel, out, candidates),
                             cutoff_for(tested_ptr.size() + context_ptr.size()));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::pair<int, int>> find_intersections_across(const std::vector<Vec3>& positions,
                                                           const std::vector<std::array<int, 3>>& triangles,
                                                           const std::vector<int>& group,
                                                           const std::atomic<bool>* cancel) {
  GEOTEXT_ASSERT(group.size() == triangles.size(), "find_intersections_across: one group per triangle");
  std::vector<std::pair<int, int>> out;
  const Soup soup = make_soup(positions, triangles);
  // Only a triangle whose box meets another group's box can meet that group: parts side by
  // side (glyph groups along a line) leave most of their faces out of the search.
  std::map<int, CGAL::Bbox_3> group_box;
  std::vector<CGAL::Bbox_3> box_of(triangles.size());
  for (int i = 0; i < static_cast<int>(triangles.size()); ++i) {
    box_of[i] = soup.at(i, 0).bbox() + soup.at(i, 1).bbox() + soup.at(i, 2).bbox();
    auto [it, fresh] = group_box.emplace(group[i], box_of[i]);
    if (!fresh) it->second += box_of[i];
  }
  auto near_another_group = [&](int i) {
    for (const auto& [g, box] : group_box)
      if (g != group[i] && CGAL::do_overlap(box, box_of[i])) return true;
    return false;
  };
  std::vector<Box> boxes;  // their addresses are the boxes' ids: filled once, then pointed to
  boxes.reserve(triangles.size());
  for (int i = 0; i < static_cast<int>(triangles.size()); ++i)
    if (near_another_group(i) && !CGAL::collinear(soup.at(i, 0), soup.at(i, 1), soup.at(i, 2)))
      boxes.push_back(Box(box_of[i], i));
  std::vector<const Box*> box_ptr;
  box_ptr.reserve(boxes.size());
  for (const Box& b : boxes) box_ptr.push_back(&b);
  size_t candidates = 0;
  const auto of_two_groups = [&group](int a, int b) { return group[a] != group[b]; };
  if (box_ptr.size() >= kSplitAt || !sweep_pairs(box_ptr, out, collector(soup, cancel, of_two_groups)))
    CGAL::box_self_intersection_d(box_ptr.begin(), box_ptr.end(),
                                  collect_into(soup, cancel, out, candidates, of_two_groups),
                                  cutoff_for(box_ptr.size()));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace geotext
