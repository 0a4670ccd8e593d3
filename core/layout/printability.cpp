#include "core/layout/printability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/base/format_number.h"

namespace geotext {
namespace {

constexpr double kInf = 1e30;
// A finding covers at least this times W^2. A convex corner of angle a escapes the disc over
// (cot(a / 2) - (pi - a) / 2) (W / 2)^2: 0.05 W^2 at 90 degrees, 0.17 W^2 at 60; a stroke half
// as wide as W already does over W^2 / 5 when it is as long as W / 2.
constexpr double kMinArea = 0.2;

// Widths in messages: three significant digits (the raster's resolution is W / 12).
std::string width_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Squared distance transform of one line (Felzenszwalb & Huttenlocher): f[i] is 0 at a
// feature and kInf elsewhere on entry, the squared distance to the nearest feature on
// return. v, z: scratch of n and n + 1 entries. |s| stays below kInf, so k never drops below 0.
void transform_line(std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                    std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  auto meet = [&](int q, int p) {  // where the parabolas from q and p cross
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
  };
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= z[k]) s = meet(q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
  }
  f.swap(d);
}

struct Grid {
  int w = 0, h = 0;
  std::vector<double> a;  // row-major
  double& at(int x, int y) { return a[static_cast<size_t>(y) * w + x]; }
  double at(int x, int y) const { return a[static_cast<size_t>(y) * w + x]; }
};

// Euclidean distance (pixels) from every pixel to the nearest pixel where `feature` is true.
Grid distance_to(const std::vector<uint8_t>& feature, int w, int h) {
  Grid g{w, h, std::vector<double>(static_cast<size_t>(w) * h)};
  for (size_t i = 0; i < g.a.size(); ++i) g.a[i] = feature[i] ? 0.0 : kInf;
  const int n = std::max(w, h);
  std::vector<double> f, d(n);
  std::vector<int> v(n);
  std::vector<double> z(n + 1);
  for (int x = 0; x < w; ++x) {
    f.assign(h, 0.0);
    d.assign(h, 0.0);
    for (int y = 0; y < h; ++y) f[y] = g.at(x, y);
    transform_line(f, d, v, z);
    for (int y = 0; y < h; ++y) g.at(x, y) = f[y];
  }
  for (int y = 0; y < h; ++y) {
    f.assign(w, 0.0);
    d.assign(w, 0.0);
    for (int x = 0; x < w; ++x) f[x] = g.at(x, y);
    transform_line(f, d, v, z);
    for (int x = 0; x < w; ++x) g.at(x, y) = std::sqrt(f[x]);
  }
  return g;
}

using Polygon2 = std::vector<Vec2>;

// Fills `label` with `value` where the polygons' nonzero winding is not 0 (and label is 0),
// at the pixel centres of a w x h raster of pixel size px from `lo`: one scanline per row.
void fill_nonzero(const std::vector<Polygon2>& polys, const Vec2& lo, double px, int w, int h,
                  uint8_t value, std::vector<uint8_t>& label) {
  std::vector<std::pair<double, int>> crossings;  // x, +1 upward / -1 downward
  for (int y = 0; y < h; ++y) {
    const double cy = lo.y + (y + 0.5) * px;
    crossings.clear();
    for (const Polygon2& poly : polys)
      for (size_t i = 0; i < poly.size(); ++i) {
        const Vec2& a = poly[i];
        const Vec2& b = poly[(i + 1) % poly.size()];
        if ((a.y <= cy) == (b.y <= cy)) continue;
        const double x = a.x + (cy - a.y) / (b.y - a.y) * (b.x - a.x);
        crossings.emplace_back(x, b.y > a.y ? 1 : -1);
      }
    std::sort(crossings.begin(), crossings.end());
    int winding = 0;
    for (size_t k = 0; k + 1 < crossings.size(); ++k) {
      winding += crossings[k].second;
      if (winding == 0) continue;
      // Pixel centres in [crossings[k].x, crossings[k + 1].x).
      const int x0 = std::max(0, static_cast<int>(std::ceil((crossings[k].first - lo.x) / px - 0.5)));
      const int x1 = std::min(w, static_cast<int>(std::ceil((crossings[k + 1].first - lo.x) / px - 0.5)));
      for (int x = x0; x < x1; ++x) {
        uint8_t& l = label[static_cast<size_t>(y) * w + x];
        if (!l) l = value;
      }
    }
  }
}

// The glyph's outlines laid flat in its tangent plane at the origin.
std::vector<Polygon2> flat_outlines(const MeshGeometry& geom, const MappedGlyph& g,
                                    const MappedGlyph& frame) {
  std::vector<Polygon2> out;
  for (const MappedContour& c : g.contours) {
    Polygon2 poly;
    for (const SurfacePoint& sp : c.path.points) {
      const Vec3 d = position(geom, sp) - frame.origin_position;
      poly.emplace_back(glm::dot(d, frame.T), glm::dot(d, frame.N));
    }
    if (poly.size() >= 3) out.push_back(std::move(poly));
  }
  return out;
}

void extend(Vec2& lo, Vec2& hi, const std::vector<Polygon2>& polys) {
  for (const Polygon2& p : polys)
    for (const Vec2& q : p) lo = glm::min(lo, q), hi = glm::max(hi, q);
}

struct Component {
  int area = 0;
  double widest = 0;  // largest distance to the other side in it, pixels
  int at = -1;        // the pixel where it is
  bool touches[3] = {false, false, false};  // labels next to it (gaps)
};

// 4-connected components of `mask`, with the largest `depth` in each.
std::vector<Component> components(const std::vector<uint8_t>& mask, const Grid& depth,
                                  const std::vector<uint8_t>& label, int w, int h) {
  std::vector<int> seen(mask.size(), 0);
  std::vector<Component> out;
  std::vector<int> stack;
  for (size_t s = 0; s < mask.size(); ++s) {
    if (!mask[s] || seen[s]) continue;
    Component c;
    stack.assign(1, static_cast<int>(s));
    seen[s] = 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      ++c.area;
      if (depth.a[i] > c.widest) c.widest = depth.a[i], c.at = i;
      const int x = i % w, y = i / w;
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
        const int j = ny[k] * w + nx[k];
        if (mask[j]) {
          if (!seen[j]) seen[j] = 1, stack.push_back(j);
        } else {
          c.touches[label[j]] = true;
        }
      }
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace

std::vector<PrintFinding> check_printability(const MeshGeometry& geom, const MappedText& text,
                                             const PrintabilityOptions& opt) {
  std::vector<PrintFinding> out;
  const double W = opt.min_feature;
  if (W > 0) {
    const double r_world = 0.5 * W;
    const int G = static_cast<int>(text.glyphs.size());
    for (int gi = 0; gi < G; ++gi) {
      const MappedGlyph& g = text.glyphs[gi];
      const std::vector<Polygon2> own = flat_outlines(geom, g, g);
      if (own.empty()) continue;
      Vec2 lo(kInf), hi(-kInf);
      extend(lo, hi, own);
      // The right-hand neighbour, when it comes within a feature of this glyph: the gap
      // between them is this glyph's to report.
      std::vector<Polygon2> next;
      int next_glyph = -1;
      for (int gj = gi + 1; gj < G && next_glyph < 0; ++gj) {
        if (text.glyphs[gj].contours.empty()) continue;
        next = flat_outlines(geom, text.glyphs[gj], g);
        Vec2 nlo(kInf), nhi(-kInf);
        extend(nlo, nhi, next);
        const bool near = nlo.x <= hi.x + W && nhi.x >= lo.x - W && nlo.y <= hi.y + W && nhi.y >= lo.y - W;
        if (!near) next.clear();
        next_glyph = gj;
      }
      Vec2 blo = lo, bhi = hi;
      if (!next.empty()) extend(blo, bhi, next);
      blo -= Vec2(2 * W);
      bhi += Vec2(2 * W);
      const double extent = std::max(bhi.x - blo.x, bhi.y - blo.y);
      const double px = std::max(W / 12, extent / 512);  // bounded cost for letters far larger than W
      const int w = static_cast<int>(std::ceil((bhi.x - blo.x) / px)) + 1;
      const int h = static_cast<int>(std::ceil((bhi.y - blo.y) / px)) + 1;
      std::vector<uint8_t> label(static_cast<size_t>(w) * h, 0);
      fill_nonzero(own, blo, px, w, h, 1, label);
      if (!next.empty()) fill_nonzero(next, blo, px, w, h, 2, label);
      const double r = r_world / px;
      const double min_area = kMinArea * W * W / (px * px);
      auto world = [&](int i) {
        const Vec2 p = blo + Vec2((i % w + 0.5) * px, (i / w + 0.5) * px);
        return g.origin_position + p.x * g.T + p.y * g.N;
      };
      // Opening (strokes) of label 1 and closing (gaps) of labels 1 and 2 by a disc of
      // radius r: a pixel is reached when a disc centre at distance >= r from the other side
      // lies within r of it.
      for (const bool strokes : {true, false}) {
        std::vector<uint8_t> region(label.size()), other(label.size()), centre(label.size());
        for (size_t i = 0; i < label.size(); ++i) {
          region[i] = strokes ? label[i] == 1 : label[i] == 0;
          other[i] = !region[i];
        }
        const Grid depth = distance_to(other, w, h);
        for (size_t i = 0; i < label.size(); ++i) centre[i] = region[i] && depth.a[i] >= r;
        const Grid reach = distance_to(centre, w, h);
        std::vector<uint8_t> thin(label.size());
        for (size_t i = 0; i < label.size(); ++i) thin[i] = region[i] && reach.a[i] > r;
        for (const Component& c : components(thin, depth, label, w, h)) {
          if (c.area < min_area) continue;
          PrintFinding f;
          f.glyph = gi;
          f.where = world(c.at);
          if (strokes) {
            f.kind = "stroke";
            f.width = std::max(px, 2 * (c.widest - 0.5) * px);
            f.message = glyph_label(&text, gi) + " has a stroke " + width_text(f.width) + opt.unit +
                        " wide, narrower than the minimum feature " + format_number(W) + opt.unit;
          } else {
            if (!c.touches[1]) continue;  // only the neighbour's: its own frame reports it
            f.kind = "gap";
            f.width = std::max(px, 2 * (c.widest - 0.5) * px);
            if (c.touches[2]) f.other = next_glyph;
            f.message = (f.other >= 0 ? "the gap between " + glyph_label(&text, gi) + " and " +
                                            glyph_label(&text, f.other)
                                      : glyph_label(&text, gi) + " has a gap") +
                        " " + width_text(f.width) + opt.unit + " wide, narrower than the minimum feature " +
                        format_number(W) + opt.unit;
          }
          out.push_back(std::move(f));
        }
      }
    }
  }
  if (opt.min_height > 0 && opt.offset > 0 && opt.offset < opt.min_height) {
    PrintFinding f;
    f.kind = "height";
    f.width = opt.offset;
    f.message = "the embossing is " + format_number(opt.offset) + opt.unit + " high, lower than the minimum height " +
                format_number(opt.min_height) + opt.unit;
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace geotext
