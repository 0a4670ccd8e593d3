// Glyph outlines through FreeType: the unscaled, unhinted outline (font units, divided by
// units_per_EM into em units), walked point by point from its on/off-curve tags rather
// than through FT_Outline_Decompose, whose integer arithmetic rounds TrueType's implied
// on-curve points (the midpoint of two consecutive off-curve points, TrueType reference
// manual, 'glyf' table) to whole font units. Here every point is held in half font units,
// so each implied point is exact, and each coordinate becomes em units with one rounding.
// Zero-length segments are dropped and the orientation is normalised from the geometry.
#include <cmath>

#include "core/base/errors.h"
#include "core/font/font.h"
#include "core/font/font_impl.h"
#include "core/font/normalize_orientation.h"

namespace geotext {

namespace {

// A point in half font units: twice the font's integer coordinates, so that the midpoint
// of two of them is again an integer pair.
struct Half {
  long long x = 0, y = 0;
  bool operator==(const Half&) const = default;
};
Half half_of(const FT_Vector& v) { return {2LL * v.x, 2LL * v.y}; }
Half midpoint(Half a, Half b) { return {(a.x + b.x) / 2, (a.y + b.y) / 2}; }

struct ContourBuilder {
  double per_half_unit = 2.0;  // 2 * units_per_EM: half font units per em
  std::vector<Contour> contours;
  Contour current;
  Half start, pen;

  Vec2 to_em(Half p) const { return Vec2(double(p.x) / per_half_unit, double(p.y) / per_half_unit); }

  void move_to(Half p) {
    close();
    start = pen = p;
  }

  void add(SegmentKind kind, std::initializer_list<Half> rest) {
    bool degenerate = true;
    for (const Half& q : rest) degenerate = degenerate && q == pen;
    if (degenerate) return;  // a zero-length segment: nothing to draw, and no tangent
    Segment s;
    s.kind = kind;
    s.p[0] = to_em(pen);
    size_t k = 1;
    for (const Half& q : rest) s.p[k++] = to_em(q);
    current.segments.push_back(s);
    pen = *(rest.end() - 1);
  }

  void close() {
    if (!(pen == start)) add(SegmentKind::Line, {start});
    if (!current.segments.empty()) contours.push_back(std::move(current));
    current = Contour{};
    pen = start;
  }
};

enum class Tag { On, Conic, Cubic };
Tag tag_of(char t) {
  switch (FT_CURVE_TAG(t)) {
    case FT_CURVE_TAG_ON: return Tag::On;
    case FT_CURVE_TAG_CONIC: return Tag::Conic;
    default: return Tag::Cubic;
  }
}

// One contour of points [first, last], walked as FreeType's own decomposition does (a
// contour may begin off-curve: it then starts at its last point if that is on-curve, else
// at the implied point between its last and first points), but with exact midpoints.
// Returns false for a malformed contour (one beginning with a cubic control point, or a
// cubic control point not followed by a second one).
bool walk_contour(const FT_Outline& o, int first, int last, ContourBuilder& b) {
  auto point = [&](int i) { return half_of(o.points[i]); };
  auto tag = [&](int i) { return tag_of(o.tags[i]); };
  if (tag(first) == Tag::Cubic) return false;
  Half start = point(first);
  int i = first + 1;
  int end = last;  // the last point still to visit
  if (tag(first) == Tag::Conic) {
    if (tag(last) == Tag::On) {
      start = point(last);
      end = last - 1;
    } else {
      start = midpoint(point(first), point(last));
    }
    i = first;  // the first point is a control point of the first segment
  }
  b.move_to(start);
  while (i <= end) {
    switch (tag(i)) {
      case Tag::On:
        b.add(SegmentKind::Line, {point(i)});
        ++i;
        break;
      case Tag::Conic: {
        Half control = point(i++);
        for (;;) {
          if (i > end) {
            b.add(SegmentKind::Quadratic, {control, start});
            break;
          }
          if (tag(i) == Tag::On) {
            b.add(SegmentKind::Quadratic, {control, point(i++)});
            break;
          }
          if (tag(i) != Tag::Conic) return false;
          const Half next = point(i++);
          b.add(SegmentKind::Quadratic, {control, midpoint(control, next)});
          control = next;
        }
        break;
      }
      case Tag::Cubic: {
        if (i + 1 > end || tag(i + 1) != Tag::Cubic) return false;
        const Half c1 = point(i), c2 = point(i + 1);
        i += 2;
        if (i <= end) {
          if (tag(i) != Tag::On) return false;
          b.add(SegmentKind::Cubic, {c1, c2, point(i++)});
        } else {
          b.add(SegmentKind::Cubic, {c1, c2, start});
        }
        break;
      }
    }
  }
  b.close();
  return true;
}

}  // namespace

GlyphOutline Font::glyph_outline(uint32_t glyph_id) const {
  const FontImpl& f = *impl_;
  ContourBuilder b;
  b.per_half_unit = 2.0 * f.units_per_em;
  {
    std::lock_guard<std::mutex> lock(f.ft_mutex);
    if (auto it = f.outlines.find(glyph_id); it != f.outlines.end()) return it->second;
    if (glyph_id >= static_cast<uint32_t>(f.face->num_glyphs))
      throw FontError("glyph id " + std::to_string(glyph_id) + " is not in '" + f.family + "' (" +
                      std::to_string(f.face->num_glyphs) + " glyphs)");
    const FT_Int32 flags = FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP |
                           FT_LOAD_IGNORE_TRANSFORM;
    if (FT_Error err = FT_Load_Glyph(f.face, glyph_id, flags))
      throw FontError("glyph id " + std::to_string(glyph_id) + " of '" + f.file +
                      "' cannot be loaded (FreeType error " + std::to_string(err) + ")");
    FT_GlyphSlot slot = f.face->glyph;
    if (slot->format != FT_GLYPH_FORMAT_OUTLINE)
      throw FontError("glyph id " + std::to_string(glyph_id) + " of '" + f.file + "' has no vector outline");
    const FT_Outline& o = slot->outline;
    int first = 0;
    for (int c = 0; c < o.n_contours; ++c) {
      const int last = o.contours[c];
      if (last < first || last >= o.n_points || !walk_contour(o, first, last, b))
        throw FontError("glyph id " + std::to_string(glyph_id) + " of '" + f.file + "' has a malformed outline (contour " +
                        std::to_string(c) + ")");
      first = last + 1;
    }
  }

  GlyphOutline out;
  out.contours = std::move(b.contours);
  normalize_orientation(out.contours);
  bool first = true;
  for (const Contour& c : out.contours)
    for (const Segment& s : c.segments)
      for (int k = 0; k < s.point_count(); ++k) {
        const Vec2& p = s.p[size_t(k)];
        out.min = first ? p : glm::min(out.min, p);
        out.max = first ? p : glm::max(out.max, p);
        first = false;
      }
  std::lock_guard<std::mutex> lock(f.ft_mutex);
  f.outlines.emplace(glyph_id, out);
  return out;
}

}  // namespace geotext
