// A loaded font face: the one resource class of core/font. It owns a FreeType face (for
// outlines) and a HarfBuzz font (for shaping); no other part of the project includes
// FreeType, HarfBuzz, FriBidi or fontconfig (core/CMakeLists.txt links them to this stage
// only).
// Fonts are found by family and style through fontconfig, or loaded from a .ttf/.otf/.ttc
// file.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/font/glyph_run.h"

namespace geotext {

// The default font: metric-compatible with the Arial the paper used.
inline constexpr const char* kDefaultFontFamily = "Liberation Sans";
inline constexpr const char* kFallbackFontFamily = "DejaVu Sans";

// One axis of a variable font set to a value in the axis's own units ("wght" 700, "wdth" 80),
// as FreeType's design coordinates and HarfBuzz's variations take it.
struct FontVariation {
  std::string axis;  // the OpenType axis tag, four characters: "wght", "wdth", "opsz", "ital"
  double value = 0.0;
  bool operator==(const FontVariation&) const = default;
};

// One design axis of a variable font (OpenType fvar), in the axis's own units.
struct FontAxis {
  std::string tag;   // "wght"
  std::string name;  // "Weight", from the font's name table ("" when it has none)
  double min = 0.0, default_value = 0.0, max = 0.0;
  bool hidden = false;  // flagged for no user interface (the font still obeys it)
};

// A named instance of a variable font ("Bold", "Condensed Light"): a point in its axes.
struct FontNamedInstance {
  std::string name;
  std::vector<FontVariation> coordinates;  // one per axis, in the font's axis order
};

struct FontImpl;  // FreeType + HarfBuzz handles; defined in core/font/font_impl.h only

// An immutable, cheaply copyable handle to one face of one font file. Copies share the
// face; all member functions are safe to call from several threads at once.
class Font {
 public:
  const std::string& family() const;  // resolved family name, e.g. "Liberation Sans"
  const std::string& style() const;   // e.g. "Regular", "Bold Italic"
  const std::string& file() const;    // absolute path of the loaded file
  int face_index() const;             // face within a collection (.ttc), else 0
  int units_per_em() const;           // the font's design units per em
  double ascender() const;            // em units, > 0
  double descender() const;           // em units, < 0
  double line_height() const;         // em units: ascender - descender + line gap
  // Variable fonts: the axes and named instances the font defines (empty for a static font)
  // and the axis values this handle's outlines and advances follow (one per axis).
  const std::vector<FontAxis>& axes() const;
  const std::vector<FontNamedInstance>& named_instances() const;
  const std::vector<FontVariation>& variations() const;

  // Glyph index of a Unicode code point; 0 (".notdef") when the font lacks it.
  uint32_t glyph_index(char32_t codepoint) const;
  bool has_glyph(char32_t codepoint) const { return glyph_index(codepoint) != 0; }
  // Horizontal advance of a glyph, em units, unhinted.
  double glyph_advance(uint32_t glyph_id) const;
  // The glyph's outline in em units relative to its origin, orientation normalised
  // (see normalize_orientation.h). Empty for blank glyphs (space). Throws FontError for a
  // glyph id the font does not have. Decomposed once per glyph, then cached.
  GlyphOutline glyph_outline(uint32_t glyph_id) const;

  const FontImpl& impl() const { return *impl_; }  // for core/font's own files only

 private:
  friend Font load_font_file(const std::string& path, int face_index, int named_instance,
                             const std::vector<FontVariation>& variations);
  explicit Font(std::shared_ptr<const FontImpl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const FontImpl> impl_;
};

// Loads a font from a spec:
//  - "" : the default font (Liberation Sans, falling back to DejaVu Sans);
//  - a family with an optional fontconfig style: "Liberation Sans", "Liberation Sans:bold",
//    "DejaVu Sans:italic", "Nimbus Sans:style=Bold Italic";
//  - a file path (.ttf, .otf, .ttc, .otc; anything containing '/'), with an optional face
//    index for collections: "fonts/x.ttc:1" or "fonts/x.ttc#1".
// Throws FontError when the family is not installed (fontconfig would substitute another
// one: the message names the closest match), the style is not available, the file is
// missing or unreadable, or it is not an OpenType/TrueType font. Loaded fonts are cached
// per spec for the life of the process (a font file replaced on disk is not reloaded).
Font load_font(const std::string& spec);
// The font of `spec` at other axis values: its own (the default instance, or the named
// instance fontconfig picked for a style such as "Inter:bold") with `variations` set over
// them. FontError for an axis the font does not have or a value outside the axis's range,
// naming the axes it has. Cached like load_font.
Font load_font(const std::string& spec, const std::vector<FontVariation>& variations);
// Loads face `face_index` of a font file, at named instance `named_instance` (1-based as
// FreeType counts them; 0: the default instance), then `variations` over that; FontError
// naming the file on failure.
Font load_font_file(const std::string& path, int face_index = 0, int named_instance = 0,
                    const std::vector<FontVariation>& variations = {});

// "wght=700,wdth=80" -> {{"wght", 700}, {"wdth", 80}} in the given order; InputError for
// anything else (a tag not four characters, a value that is not a number, an axis twice).
std::vector<FontVariation> parse_font_variations(const std::string& text);
// The inverse: "wght=700,wdth=80" ("" for none), values in shortest round-trip form.
std::string format_font_variations(const std::vector<FontVariation>& variations);

// One installed family, for `geotext fonts`. styles[i], files[i] and face_indices[i]
// describe the same face. Only faces GeoText can load (TrueType/CFF) are listed.
// A variable font's named instances are styles like any other (named_instances[i] > 0);
// the variable faces themselves are listed apart, in variable_files (load them with
// load_font_file for their axes).
struct FontFamily {
  std::string family;              // as load_font() accepts it
  std::vector<std::string> styles;  // e.g. "Regular", "Bold", sorted
  std::vector<std::string> files;   // absolute paths
  std::vector<int> face_indices;    // index within files[i] (collections), else 0
  std::vector<int> named_instances; // 1-based named instance of a variable font, else 0
  std::vector<std::string> variable_files;  // the variable faces, sorted
  std::vector<int> variable_face_indices;
};
// Every installed family fontconfig knows, sorted by name.
std::vector<FontFamily> list_font_families();

}  // namespace geotext
