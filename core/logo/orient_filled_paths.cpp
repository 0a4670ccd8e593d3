// SVG fill rules as orientations under the nonzero rule; see orient_filled_paths.h.
#include "core/logo/orient_filled_paths.h"

#include <cmath>

#include "core/font/normalize_orientation.h"

namespace geotext {

std::vector<Contour> orient_filled_paths(std::vector<FilledPath> paths) {
  std::vector<Contour> out;
  for (FilledPath& path : paths) {
    if (path.rule == FillRule::EvenOdd) {
      normalize_orientation(path.contours);  // depth parity, as for a font's glyph
      for (Contour& c : path.contours) out.push_back(std::move(c));
      continue;
    }
    double total = 0.0;
    std::vector<Contour> kept;
    for (Contour& c : path.contours) {
      c.signed_area = contour_signed_area(c);
      if (std::abs(c.signed_area) < 1e-12) continue;  // no fill, and no direction to keep
      total += c.signed_area;
      kept.push_back(std::move(c));
    }
    // Reversing every contour negates every winding number: the region stays the same
    // under nonzero, and a path drawn clockwise no longer cancels its neighbours.
    const bool flip = total < 0.0;
    for (Contour& c : kept) {
      if (flip) reverse_contour(c);  // negates signed_area too
      c.winding = c.signed_area > 0.0 ? +1 : -1;
      out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace geotext
