// read_svg_logo against shapes whose areas are known: squares, circles and rings (arcs as
// cubics), both fill rules, transforms, and the bad documents whose messages must name the
// element.
#include "core/logo/read_svg_logo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/base/errors.h"
#include "core/font/normalize_orientation.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

constexpr double kPi = std::numbers::pi;

SvgLogo parse(const std::string& body) {
  return parse_svg_logo("<svg xmlns=\"http://www.w3.org/2000/svg\">" + body + "</svg>", "logo.svg");
}

double total_area(const SvgLogo& logo) {
  double a = 0.0;
  for (const Contour& c : logo.contours) a += contour_signed_area(c);
  return a;
}

Vec2 eval(const Segment& s, double t) {
  const double u = 1.0 - t;
  switch (s.kind) {
    case SegmentKind::Line: return u * s.p[0] + t * s.p[1];
    case SegmentKind::Quadratic: return u * u * s.p[0] + 2 * u * t * s.p[1] + t * t * s.p[2];
    case SegmentKind::Cubic:
      return u * u * u * s.p[0] + 3 * u * u * t * s.p[1] + 3 * u * t * t * s.p[2] + t * t * t * s.p[3];
  }
  return s.p[0];
}

// The winding number at q over all contours (each flattened finely): what the cut stage's
// nonzero rule sees.
int winding_at(const SvgLogo& logo, Vec2 q) {
  int w = 0;
  for (const Contour& c : logo.contours) {
    std::vector<Vec2> poly;
    for (const Segment& s : c.segments)
      for (int k = 0; k < 64; ++k) poly.push_back(eval(s, k / 64.0));
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
      if ((a.y <= q.y) != (b.y <= q.y)) {
        const double x = a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y);
        if (x > q.x) w += b.y > a.y ? 1 : -1;
      }
    }
  }
  return w;
}

// The area where the winding number is nonzero, sampled on an n x n grid over the box.
double filled_area(const SvgLogo& logo, int n = 300) {
  const Vec2 d = (logo.max - logo.min) / double(n);
  int hits = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      hits += winding_at(logo, logo.min + Vec2((i + 0.5) * d.x, (j + 0.5) * d.y)) != 0;
  return hits * d.x * d.y;
}

std::string message_of(const std::string& body) {
  try {
    parse(body);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ReadSvgLogo, RectIsOneCounterClockwiseContourWithYUp) {
  const SvgLogo logo = parse(R"svg(<rect x="1" y="2" width="2" height="3"/>)svg");
  ASSERT_EQ(logo.contours.size(), 1u);
  EXPECT_EQ(logo.filled_shapes, 1);
  EXPECT_NEAR(logo.contours[0].signed_area, 6.0, 1e-12);
  EXPECT_EQ(logo.contours[0].winding, +1);
  EXPECT_NEAR(logo.min.x, 1.0, 1e-12);
  EXPECT_NEAR(logo.max.x, 3.0, 1e-12);
  EXPECT_NEAR(logo.min.y, -5.0, 1e-12);  // y negated: SVG's y grows downwards
  EXPECT_NEAR(logo.max.y, -2.0, 1e-12);
}

TEST(ReadSvgLogo, CircleIsCubicsWithTheDiscArea) {
  const SvgLogo logo = parse(R"svg(<circle cx="10" cy="10" r="5"/>)svg");
  ASSERT_EQ(logo.contours.size(), 1u);
  for (const Segment& s : logo.contours[0].segments) EXPECT_EQ(s.kind, SegmentKind::Cubic);
  EXPECT_NEAR(total_area(logo), kPi * 25.0, 1e-3 * kPi * 25.0);
  EXPECT_NEAR(logo.max.x - logo.min.x, 10.0, 1e-9);
}

TEST(ReadSvgLogo, BoxIsTheOutlinesNotTheControlPoints) {
  // Arcs split where svgpp splits them: the circle's extremes lie inside cubic pieces,
  // whose control points reach beyond it.
  const SvgLogo logo = parse(R"svg(<path d="M 30 0 A 30 30 0 1 0 -30 0 A 30 30 0 1 0 30 0 Z"/>)svg");
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_NEAR(logo.min[axis], -30.0, 0.01) << axis;
    EXPECT_NEAR(logo.max[axis], 30.0, 0.01) << axis;
  }
  // The parabola's peak, not its control point: y = 1 (up), not 2.
  const SvgLogo q = parse(R"svg(<path d="M 0 0 Q 1 -2 2 0 Z"/>)svg");
  EXPECT_NEAR(q.max.y, 1.0, 1e-12);
}

TEST(ReadSvgLogo, QuadraticSegmentsStayQuadratic) {
  // The parabola over [0, 2] peaking at height 1 closes an area of 2/3 * 2 * 1.
  const SvgLogo logo = parse(R"svg(<path d="M 0 0 Q 1 -2 2 0 Z"/>)svg");
  ASSERT_EQ(logo.contours.size(), 1u);
  ASSERT_EQ(logo.contours[0].segments.size(), 2u);  // the curve and the closing line
  int quadratics = 0;
  for (const Segment& s : logo.contours[0].segments) quadratics += s.kind == SegmentKind::Quadratic;
  EXPECT_EQ(quadratics, 1);
  EXPECT_NEAR(total_area(logo), 4.0 / 3.0, 1e-12);
}

TEST(ReadSvgLogo, RingUnderEvenOddFromTwoCirclesTheSameWayRound) {
  const SvgLogo logo = parse(R"svg(<path fill-rule="evenodd" d="M 30 0 A 30 30 0 1 0 -30 0 A 30 30 0 1 0 30 0 Z
                                                            M 10 0 A 10 10 0 1 0 -10 0 A 10 10 0 1 0 10 0 Z"/>)svg");
  ASSERT_EQ(logo.contours.size(), 2u);
  EXPECT_NEAR(total_area(logo), kPi * (900.0 - 100.0), 1e-3 * kPi * 800.0);
  EXPECT_EQ(winding_at(logo, Vec2(0.0, 0.0)), 0);  // the hole
  EXPECT_EQ(winding_at(logo, Vec2(20.0, 0.0)), 1);
}

TEST(ReadSvgLogo, RingUnderNonZeroFromCirclesOfOppositeDirections) {
  // sweep-flag 0 and 1: the inner circle runs the other way, which makes the hole.
  const SvgLogo logo = parse(R"svg(<path d="M 30 0 A 30 30 0 1 0 -30 0 A 30 30 0 1 0 30 0 Z
                                         M 10 0 A 10 10 0 1 1 -10 0 A 10 10 0 1 1 10 0 Z"/>)svg");
  ASSERT_EQ(logo.contours.size(), 2u);
  EXPECT_NEAR(total_area(logo), kPi * 800.0, 1e-3 * kPi * 800.0);
  EXPECT_EQ(winding_at(logo, Vec2(0.0, 0.0)), 0);
}

TEST(ReadSvgLogo, NonZeroCirclesTheSameWayRoundFillTheWholeDisc) {
  const SvgLogo logo = parse(R"svg(<path d="M 30 0 A 30 30 0 1 0 -30 0 A 30 30 0 1 0 30 0 Z
                                         M 10 0 A 10 10 0 1 0 -10 0 A 10 10 0 1 0 10 0 Z"/>)svg");
  EXPECT_NE(winding_at(logo, Vec2(0.0, 0.0)), 0);
  EXPECT_NEAR(filled_area(logo), kPi * 900.0, 0.01 * kPi * 900.0);
}

TEST(ReadSvgLogo, OverlappingSquaresOfOppositeDirectionsUnion) {
  // Two 2 x 2 squares overlapping in a 1 x 1 square, one drawn clockwise on screen and one
  // counter-clockwise, each its own path: the union (area 7), no hole where they overlap.
  const SvgLogo logo = parse(R"svg(<path d="M 0 0 L 2 0 L 2 2 L 0 2 Z"/>
                                <path d="M 1 1 L 1 3 L 3 3 L 3 1 Z"/>)svg");
  ASSERT_EQ(logo.contours.size(), 2u);
  for (const Contour& c : logo.contours) EXPECT_GT(c.signed_area, 0.0);
  EXPECT_EQ(winding_at(logo, Vec2(1.5, -1.5)), 2);
  EXPECT_NEAR(filled_area(logo), 7.0, 0.05);
}

TEST(ReadSvgLogo, TransformsComposeFromTheRootDown) {
  // rotate(90) takes the 2 x 1 rect [0,2] x [0,1] to [-1,0] x [0,2]; the group then moves
  // it by 10 in x and scales y by 3 (after the rotation): [9,10] x [0,6], area 6.
  const SvgLogo logo = parse(R"svg(<g transform="translate(10 0) scale(1 3)">
                                  <rect width="2" height="1" transform="rotate(90)"/></g>)svg");
  EXPECT_NEAR(logo.min.x, 9.0, 1e-9);
  EXPECT_NEAR(logo.max.x, 10.0, 1e-9);
  EXPECT_NEAR(logo.min.y, -6.0, 1e-9);
  EXPECT_NEAR(logo.max.y, 0.0, 1e-9);
  EXPECT_NEAR(total_area(logo), 6.0, 1e-9);
}

TEST(ReadSvgLogo, MirroringTransformKeepsTheAreaPositive) {
  const SvgLogo logo = parse(R"svg(<rect width="2" height="1" transform="scale(-1 1)"/>)svg");
  EXPECT_NEAR(total_area(logo), 2.0, 1e-12);
}

TEST(ReadSvgLogo, UnfilledAndHiddenShapesAreSkipped) {
  const SvgLogo logo = parse(R"svg(<rect width="1" height="1" fill="none"/>
                                <rect width="1" height="1" style="fill: none"/>
                                <g display="none"><rect width="1" height="1"/></g>
                                <g fill="none"><rect width="1" height="1"/>
                                  <rect x="5" width="2" height="1" fill="red"/></g>)svg");
  EXPECT_EQ(logo.filled_shapes, 1);
  EXPECT_NEAR(total_area(logo), 2.0, 1e-12);
  EXPECT_NEAR(logo.min.x, 5.0, 1e-12);
}

TEST(ReadSvgLogo, EvenOddIsInheritedFromAGroup) {
  const SvgLogo logo = parse(R"svg(<g fill-rule="evenodd"><path d="M 0 0 H 4 V 4 H 0 Z M 1 1 H 3 V 3 H 1 Z"/></g>)svg");
  EXPECT_NEAR(total_area(logo), 16.0 - 4.0, 1e-12);
  EXPECT_EQ(winding_at(logo, Vec2(2.0, -2.0)), 0);
}

TEST(ReadSvgLogo, BadPathDataNamesTheElementAndWhere) {
  const std::string m = message_of(R"svg(<path d="M 0 0 L 1 0 L 0 1 Z"/>
<path d="M 0 0 L 1 0 L 0 1 Z"/>
<g><path d="M 0 0 L 1 1 Q 1"/></g>)svg");
  EXPECT_NE(m.find("logo.svg: <path> 3 (line 3)"), std::string::npos) << m;
  EXPECT_NE(m.find("bad path data at 'Q 1'"), std::string::npos) << m;
}

TEST(ReadSvgLogo, BadAttributesNameTheElement) {
  std::string m = message_of(R"svg(<rect width="-1" height="1"/>)svg");
  EXPECT_NE(m.find("<rect> 1"), std::string::npos) << m;
  EXPECT_NE(m.find("width"), std::string::npos) << m;
  m = message_of(R"svg(<polygon points="0 0 1"/>)svg");
  EXPECT_NE(m.find("<polygon> 1"), std::string::npos) << m;
  m = message_of(R"svg(<circle r="1" transform="rotate(x)"/>)svg");
  EXPECT_NE(m.find("<circle> 1"), std::string::npos) << m;
  EXPECT_NE(m.find("transform"), std::string::npos) << m;
}

TEST(ReadSvgLogo, DocumentsWithoutFilledShapesAreRefused) {
  EXPECT_EQ(message_of(R"svg(<rect width="1" height="1" fill="none"/>)svg"), "logo.svg has no filled shapes");
  EXPECT_EQ(message_of(R"svg(<text>GeoText</text>)svg"), "logo.svg has no filled shapes");
  EXPECT_EQ(message_of(""), "logo.svg has no filled shapes");
  EXPECT_EQ(message_of(R"svg(<path d="M 0 0 L 1 1 Z"/>)svg"), "logo.svg has no filled shapes");  // no area
}

TEST(ReadSvgLogo, NotSvgIsAnIoOrInputError) {
  EXPECT_THROW(parse_svg_logo("<svg><rect", "broken.svg"), IoError);
  try {
    parse_svg_logo("<svg><rect", "broken.svg");
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("broken.svg:", 0), 0u) << e.what();
  }
  try {
    parse_svg_logo("<html/>", "page.svg");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("page.svg: not an SVG file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_svg_logo("/nonexistent-dir/logo.svg"), IoError);
}

TEST(ReadSvgLogo, BundledSampleIsAStarAndARing) {
  const SvgLogo logo = read_svg_logo(std::string(GEOTEXT_SOURCE_DIR) + "/assets/logo.svg");
  EXPECT_EQ(logo.filled_shapes, 2);
  ASSERT_EQ(logo.contours.size(), 3u);  // the star, the ring's two circles
  EXPECT_EQ(winding_at(logo, Vec2(75.0, -25.0)), 0);  // the ring's hole
  EXPECT_EQ(winding_at(logo, Vec2(25.0, -26.0)), 1);  // the star's centre
  EXPECT_EQ(winding_at(logo, Vec2(90.0, -25.0)), 1);  // the ring
  // Ring pi (20^2 - 11^2) plus the star: ten triangles from the centre, outer radius 22,
  // inner 0.42 * 22, 36 degrees apart.
  const double star = 10 * 0.5 * 22.0 * (0.42 * 22.0) * std::sin(kPi / 5);
  EXPECT_NEAR(total_area(logo), kPi * (400.0 - 121.0) + star, 0.01 * star);
}

}  // namespace
}  // namespace geotext
