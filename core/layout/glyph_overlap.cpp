// Planar overlap tests for layout; see glyph_overlap.h.
#include "core/layout/glyph_overlap.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <iterator>
#include <limits>

namespace geotext {
namespace {

Vec2 bezier(const std::array<Vec2, 4>& c, int count, double t) {
  std::array<Vec2, 4> p = c;
  for (int level = count - 1; level > 0; --level)
    for (int i = 0; i < level; ++i) p[i] = p[i] * (1 - t) + p[i + 1] * t;
  return p[0];
}

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// Proper crossing of segments ab and cd (strict: shared endpoints and touching do not count).
bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

}  // namespace

std::vector<std::vector<Vec2>> chart_outline(const GlyphSkeleton& sk, const std::vector<Vec2>& pts,
                                             int samples) {
  std::vector<std::vector<Vec2>> out;
  for (const auto& contour : sk.contours) {
    std::vector<Vec2> poly;
    for (const auto& seg : contour) {
      std::array<Vec2, 4> c{};
      for (int k = 0; k < seg.count; ++k) c[k] = pts[seg.idx[k]];
      const int steps = seg.kind == SegmentKind::Line ? 1 : std::max(1, samples);
      for (int j = 0; j < steps; ++j) poly.push_back(bezier(c, seg.count, static_cast<double>(j) / steps));
    }
    out.push_back(std::move(poly));
  }
  return out;
}

int count_crossings(const std::vector<std::vector<Vec2>>& polys) {
  struct Edge {
    Vec2 a, b, lo, hi;
    int poly, index, size;
  };
  std::vector<Edge> edges;
  for (size_t p = 0; p < polys.size(); ++p) {
    const int n = static_cast<int>(polys[p].size());
    for (int i = 0; i < n; ++i) {
      const Vec2 a = polys[p][i], b = polys[p][(i + 1) % n];
      edges.push_back({a, b, glm::min(a, b), glm::max(a, b), static_cast<int>(p), i, n});
    }
  }
  // Sweep on x so the pair tests cost what overlaps, not n^2 on long outlines.
  std::sort(edges.begin(), edges.end(), [](const Edge& u, const Edge& v) { return u.lo.x < v.lo.x; });
  int count = 0;
  for (size_t i = 0; i < edges.size(); ++i) {
    const Edge& e = edges[i];
    for (size_t j = i + 1; j < edges.size() && edges[j].lo.x <= e.hi.x; ++j) {
      const Edge& f = edges[j];
      if (f.lo.y > e.hi.y || f.hi.y < e.lo.y) continue;
      if (e.poly == f.poly) {
        const int d = std::abs(e.index - f.index);
        if (d <= 1 || d == e.size - 1) continue;  // adjacent edges share an endpoint
      }
      if (segments_cross(e.a, e.b, f.a, f.b)) ++count;
    }
  }
  return count;
}

int count_surface_crossings(const MeshGeometry& geom, const std::vector<MappedContour>& contours) {
  struct Piece {
    int face, contour, index;
  };
  std::vector<Piece> pieces;
  for (size_t c = 0; c < contours.size(); ++c) {
    const auto& pts = contours[c].path.points;
    const int n = static_cast<int>(pts.size());
    if (n < 3) continue;
    for (int i = 0; i < n; ++i)
      if (const auto f = common_face(geom, pts[i], pts[(i + 1) % n]); f && geom.face_area[*f] > 0)
        pieces.push_back({*f, static_cast<int>(c), i});
  }
  // Pieces grouped by face; only faces holding two pieces that are not neighbours along
  // one contour can hold a crossing.
  std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) {
    return a.face != b.face ? a.face < b.face : a.contour != b.contour ? a.contour < b.contour : a.index < b.index;
  });
  auto neighbours = [&](const Piece& u, const Piece& v) {
    if (u.contour != v.contour) return false;
    const int d = std::abs(u.index - v.index);
    return d <= 1 || d == static_cast<int>(contours[u.contour].path.points.size()) - 1;
  };
  auto at = [&](int face, const SurfacePoint& s) {
    const Vec3 b = point_in_face(geom, face, s).bary;
    const auto& L = geom.layout[face];
    return b.x * L[0] + b.y * L[1] + b.z * L[2];
  };
  int count = 0;
  std::vector<std::array<Vec2, 2>> seg;
  for (size_t lo = 0; lo < pieces.size();) {
    size_t hi = lo + 1;
    while (hi < pieces.size() && pieces[hi].face == pieces[lo].face) ++hi;
    bool any = false;
    for (size_t i = lo; i < hi && !any; ++i)
      for (size_t j = i + 1; j < hi && !any; ++j) any = !neighbours(pieces[i], pieces[j]);
    if (any) {
      seg.clear();
      for (size_t i = lo; i < hi; ++i) {
        const auto& pts = contours[pieces[i].contour].path.points;
        const int n = static_cast<int>(pts.size());
        seg.push_back({at(pieces[i].face, pts[pieces[i].index]), at(pieces[i].face, pts[(pieces[i].index + 1) % n])});
      }
      for (size_t i = lo; i < hi; ++i)
        for (size_t j = i + 1; j < hi; ++j)
          if (!neighbours(pieces[i], pieces[j]) &&
              segments_cross(seg[i - lo][0], seg[i - lo][1], seg[j - lo][0], seg[j - lo][1]))
            ++count;
    }
    lo = hi;
  }
  return count;
}

namespace {

template <class V>
int turnbacks(const std::vector<V>& p, double cos_limit, double min_chord) {
  const int n = static_cast<int>(p.size());
  if (n < 3) return 0;
  std::vector<char> sharp(n, 0);
  for (int i = 0; i < n; ++i) {
    int j = 1, k = 1;
    while (j < n && glm::length(p[i] - p[(i - j + n) % n]) < min_chord) ++j;
    while (k < n && glm::length(p[(i + k) % n] - p[i]) < min_chord) ++k;
    if (j >= n || k >= n) continue;
    const V a = p[i] - p[(i - j + n) % n], b = p[(i + k) % n] - p[i];
    sharp[i] = glm::dot(a, b) < cos_limit * glm::length(a) * glm::length(b);
  }
  // One place per run of sharp points around the closed polyline.
  int count = 0;
  for (int i = 0; i < n; ++i)
    if (sharp[i] && !sharp[(i - 1 + n) % n]) ++count;
  if (count == 0 && sharp[0]) count = 1;  // every point sharp
  return count;
}

}  // namespace

int count_turnbacks(const std::vector<std::vector<Vec2>>& polylines, double cos_limit, double min_chord) {
  int count = 0;
  for (const auto& p : polylines) count += turnbacks(p, cos_limit, min_chord);
  return count;
}

int count_surface_turnbacks(const MeshGeometry& geom, const std::vector<MappedContour>& contours,
                            double cos_limit, double min_chord) {
  int count = 0;
  std::vector<Vec3> p;
  for (const MappedContour& c : contours) {
    p.clear();
    for (const SurfacePoint& s : c.path.points) p.push_back(position(geom, s));
    count += turnbacks(p, cos_limit, min_chord);
  }
  return count;
}

double convex_overlap_depth(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() < 3 || b.size() < 3) return -std::numeric_limits<double>::infinity();
  double depth = std::numeric_limits<double>::infinity();
  auto on_edges_of = [&](const std::vector<Vec2>& p) {
    const size_t n = p.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2 e = p[(i + 1) % n] - p[i];
      const double len = glm::length(e);
      if (!(len > 0)) continue;
      const Vec2 axis(-e.y / len, e.x / len);
      double amin = std::numeric_limits<double>::infinity(), amax = -amin;
      double bmin = amin, bmax = -amin;
      for (const Vec2& q : a) {
        amin = std::min(amin, glm::dot(q, axis));
        amax = std::max(amax, glm::dot(q, axis));
      }
      for (const Vec2& q : b) {
        bmin = std::min(bmin, glm::dot(q, axis));
        bmax = std::max(bmax, glm::dot(q, axis));
      }
      depth = std::min(depth, std::min(amax, bmax) - std::max(amin, bmin));
    }
  };
  on_edges_of(a);
  on_edges_of(b);
  return depth;
}

std::vector<Vec2> convex_hull(const std::vector<Vec2>& points) {
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
  std::vector<Point> in, hull;
  in.reserve(points.size());
  for (const Vec2& p : points) in.emplace_back(p.x, p.y);
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(hull));
  std::vector<Vec2> out;
  out.reserve(hull.size());
  for (const Point& p : hull) out.emplace_back(p.x(), p.y());
  return out;
}

}  // namespace geotext
