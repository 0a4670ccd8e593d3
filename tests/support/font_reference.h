// Glyph outlines read independently of FreeType, by fontTools (tests/tools/font_outline.py),
// for tests that compare the project's outlines with the font's own points. Tests skip with
// the reason when python3 or fontTools is missing.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/font/glyph_run.h"

namespace geotext::test {

struct ReferenceSegment {
  SegmentKind kind = SegmentKind::Line;
  std::vector<Vec2> points;  // font units: start, control points, end
};
using ReferenceContour = std::vector<ReferenceSegment>;

struct FontReference {
  int units_per_em = 0;
  std::map<uint32_t, std::vector<ReferenceContour>> glyphs;  // by glyph id
};

// Reads the outlines of `glyph_ids` from face `face_index` of `font_file`. nullopt when the
// reader cannot run (no python3 with fontTools), with the reason in `why`.
// `location`: a variable font's axis values ("wght=700"), "" for its default instance.
std::optional<FontReference> read_font_reference(const std::string& font_file, int face_index,
                                                 const std::vector<uint32_t>& glyph_ids, std::string& why,
                                                 const std::string& location = "");

// The largest distance, in em units, between a segment of `ref` (font units, divided by
// units_per_em) and the segment of `got` (em units) that matches it best: same kind, the same
// points in the same or the reverse order (a contour may be reversed by orientation
// normalisation and may start elsewhere). Infinity when the segment counts differ or a segment
// has no counterpart of its kind; `detail` then says which.
double outline_mismatch(const std::vector<std::vector<Segment>>& got, const std::vector<ReferenceContour>& ref,
                        int units_per_em, std::string* detail = nullptr);

}  // namespace geotext::test
