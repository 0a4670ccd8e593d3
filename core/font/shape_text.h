// Text shaping with HarfBuzz: UTF-8 text -> a GlyphRun of positioned glyphs with their
// outlines, in em units (em square = 1). Kerning, ligatures and script detection come from
// HarfBuzz (hb_buffer_guess_segment_properties), so Arabic and Hebrew come out right-to-left
// and joined. Text that mixes directions or scripts ("Cafe شاي 42") is split into runs and
// put in visual order by the Unicode bidirectional algorithm (FriBidi), the paragraph's
// direction taken from its first strong character; each run is shaped with its own
// direction and script.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/font/font.h"
#include "core/font/glyph_run.h"

namespace geotext {

enum class TextDirection { Auto, LeftToRight, RightToLeft };

struct ShapeOptions {
  // Auto: runs in visual order by the bidirectional algorithm. LeftToRight / RightToLeft:
  // the whole text as one run in that direction (no reordering).
  TextDirection direction = TextDirection::Auto;
  std::string script;    // ISO 15924 tag ("Latn", "Arab"), the whole text as one run;
                         // empty: each run's own, guessed from the text
  std::string language;  // BCP 47 tag ("en", "ar"); empty: HarfBuzz's guess
  bool kerning = true;   // OpenType "kern"
  bool ligatures = true; // OpenType "liga" (standard ligatures such as "fi")
  std::vector<std::string> features;  // more HarfBuzz feature strings: "smcp", "-calt", "ss01"
  bool allow_missing = false;  // false: a missing glyph throws FontError; true: it is data
  bool outlines = true;        // fill ShapedGlyph::outline (false: positions only)
};

// Shapes `utf8` with `font`. Glyphs come in visual order, left to right (for a
// right-to-left run the first glyph is the leftmost; run.right_to_left is set when the text,
// or its paragraph direction when it mixes directions, is right to left); pen
// positions and advances are in em units with the pen starting at x = 0. Each glyph's
// `text` is the UTF-8 of its cluster. A non-whitespace character the font has no glyph
// for is listed in run.missing and, unless opt.allow_missing, throws FontError
// "glyph 'ß' (U+00DF) is not in 'Foo'". Invalid UTF-8 throws InputError with the byte offset.
GlyphRun shape_text(const Font& font, std::string_view utf8, const ShapeOptions& opt = {});

}  // namespace geotext
