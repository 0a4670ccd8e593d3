// The search behind a glyph's shift along the curve (GeoText paper §4: a glyph that folds or
// collides moves forward until it no longer does): the least shift at which a probe of the
// glyph's place is no longer bad, to a tolerance (docs/ARCHITECTURE.md, "Lines and font
// instances").
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace geotext {

// One place tried by a shift search: whether the glyph is still bad there, and how far it
// looks from the boundary between bad and good places (negative when bad; NaN: unknown).
struct ShiftProbe {
  bool bad = false;
  double clearance = std::numeric_limits<double>::quiet_NaN();
  static ShiftProbe only(bool bad) { return {bad, std::numeric_limits<double>::quiet_NaN()}; }
};

// Smallest shift d in (0, limit] at which probe(d) is not bad: doubling steps from `step`,
// then the bracket [bad, good] narrowed to `tol`. Where both ends of the bracket carry a
// clearance, the next place is interpolated between them by the ITP method (regula falsi,
// truncated toward the midpoint and projected so the search never takes more than one step
// beyond bisection's; Oliveira & Takahashi, ACM TOMS 47(1), 2020): the clearance of two
// boxes changes with the shift in a few linear pieces, so a few steps find the place that
// bisection needs ten for. Without clearances every step is the midpoint. `at_zero`: the
// clearance at d = 0, which is bad. nullopt when even the limit is bad.
template <class Try>
std::optional<double> search_shift(Try probe, double step, double limit, double tol,
                                   double at_zero = std::numeric_limits<double>::quiet_NaN()) {
  if (!(limit > 0)) return std::nullopt;
  double lo = 0.0, hi = std::min(step, limit), y_lo = at_zero;
  ShiftProbe p = probe(hi);
  while (p.bad) {
    if (hi >= limit) return std::nullopt;
    lo = hi;
    y_lo = p.clearance;
    hi = std::min(2 * hi, limit);
    p = probe(hi);
  }
  double y_hi = p.clearance;
  const double width = hi - lo;
  // Truncation kappa_1 (b - a)^2 with kappa_2 = 2 and n_0 = 1 spare step. kappa_1 is far
  // below the paper's 0.2 / (b - a): the clearance is piecewise linear, and a small offset
  // from the regula falsi point brackets a root on a linear piece in two or three steps
  // (the drag benchmark's searches take 5.9 probes, 7.4 with 0.2, 12.1 by bisection).
  const double kappa = 0.001 / width;
  const int most = (width > tol ? static_cast<int>(std::ceil(std::log2(width / tol))) : 0) + 1;
  // After `most` steps the bracket is at most tol wide in exact arithmetic; rounding can
  // leave it an ulp wider, which is not worth a step more.
  for (int it = 0; it < std::min(most, 40) && hi - lo > tol; ++it) {
    const double mid = 0.5 * (lo + hi);
    double x = mid;
    if (std::isfinite(y_lo) && std::isfinite(y_hi) && y_lo < 0 && y_hi >= 0) {
      const double falsi = (y_hi * lo - y_lo * hi) / (y_hi - y_lo);
      const double toward_mid = mid >= falsi ? 1.0 : -1.0;
      const double delta = kappa * (hi - lo) * (hi - lo);
      const double truncated = delta <= std::abs(mid - falsi) ? falsi + toward_mid * delta : mid;
      const double radius = 0.5 * tol * std::ldexp(1.0, most - it) - 0.5 * (hi - lo);
      x = std::abs(truncated - mid) <= radius ? truncated : mid - toward_mid * radius;
    }
    const ShiftProbe q = probe(x);
    if (q.bad) {
      lo = x;
      y_lo = q.clearance;
    } else {
      hi = x;
      y_hi = q.clearance;
    }
  }
  return hi;
}

}  // namespace geotext
