// Private to core/font: the FreeType and HarfBuzz handles behind a Font. Only the wrapper
// files of this folder include this header (and with it FreeType and HarfBuzz).
#pragma once

#include <ft2build.h>
#include FT_FREETYPE_H
#include <hb.h>

#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/font/font.h"
#include "core/font/glyph_run.h"

namespace geotext {

struct FontImpl {
  FT_Library library = nullptr;  // one library per face: FreeType libraries are not thread-safe
  FT_Face face = nullptr;
  hb_font_t* hb_font = nullptr;  // HarfBuzz's own OpenType functions, unhinted, scale = units_per_em
  std::string family, style, file;
  int face_index = 0;
  int units_per_em = 1000;
  double ascender = 0.8, descender = -0.2, line_height = 1.2;  // em units
  std::vector<FontAxis> axes;                   // fvar axes (variable fonts), font order
  std::vector<FontNamedInstance> named_instances;
  std::vector<FontVariation> variations;        // applied axis values, one per axis
  mutable std::mutex ft_mutex;  // guards `face` and `outlines`: FreeType faces are not thread-safe
  mutable std::unordered_map<uint32_t, GlyphOutline> outlines;  // decomposed once per glyph

  FontImpl() = default;
  FontImpl(const FontImpl&) = delete;
  FontImpl& operator=(const FontImpl&) = delete;
  ~FontImpl() {
    if (hb_font) hb_font_destroy(hb_font);
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

// Reads the fvar axes and named instances of `impl`'s HarfBuzz face (font_variations.cpp).
void read_variation_axes(FontImpl& impl);
// Sets the axis values (missing axes keep impl.variations') on both FreeType's face and
// HarfBuzz's font; FontError for an unknown axis or a value out of range.
void apply_variations(FontImpl& impl, const std::vector<FontVariation>& values);

}  // namespace geotext
