// Font lookup and loading: fontconfig resolves a family and style to a file, FreeType
// opens the face for outlines, HarfBuzz opens the same file for shaping. This file and
// its siblings in core/font are the only ones that include those libraries.
#include "core/font/font.h"

#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <tuple>

#include "core/base/errors.h"
#include "core/font/font_impl.h"
#include FT_FONT_FORMATS_H

namespace geotext {

const std::string& Font::family() const { return impl_->family; }
const std::string& Font::style() const { return impl_->style; }
const std::string& Font::file() const { return impl_->file; }
int Font::face_index() const { return impl_->face_index; }
int Font::units_per_em() const { return impl_->units_per_em; }
double Font::ascender() const { return impl_->ascender; }
double Font::descender() const { return impl_->descender; }
double Font::line_height() const { return impl_->line_height; }
const std::vector<FontAxis>& Font::axes() const { return impl_->axes; }
const std::vector<FontNamedInstance>& Font::named_instances() const { return impl_->named_instances; }
const std::vector<FontVariation>& Font::variations() const { return impl_->variations; }

uint32_t Font::glyph_index(char32_t codepoint) const {
  hb_codepoint_t glyph = 0;
  return hb_font_get_nominal_glyph(impl_->hb_font, codepoint, &glyph) ? glyph : 0;
}

double Font::glyph_advance(uint32_t glyph_id) const {
  return double(hb_font_get_glyph_h_advance(impl_->hb_font, glyph_id)) / impl_->units_per_em;
}

namespace {

std::string ft_error_text(FT_Error err) {
  const char* s = FT_Error_String(err);
  return s ? std::string(s) : "FreeType error " + std::to_string(err);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with_font_extension(const std::string& s) {
  const std::string l = lower(s);
  for (const char* ext : {".ttf", ".otf", ".ttc", ".otc", ".pfb", ".pfa", ".t1", ".woff", ".woff2"}) {
    const std::string e = ext;
    if (l.size() >= e.size() && l.compare(l.size() - e.size(), e.size(), e) == 0) return true;
  }
  return false;
}

// The process-wide fontconfig configuration, built once (fontconfig's init is not
// thread-safe; its queries on a loaded config are).
FcConfig* fontconfig() {
  static std::once_flag once;
  static FcConfig* config = nullptr;
  std::call_once(once, [] {
    config = FcInitLoadConfigAndFonts();
    // Give fontconfig's one-time allocations back at exit, so leak checkers stay quiet.
    std::atexit([] {
      if (config) FcConfigDestroy(config);
      FcFini();
    });
  });
  if (!config) throw FontError("fontconfig could not load its configuration");
  return config;
}

std::string pattern_string(FcPattern* p, const char* object, int index = 0) {
  FcChar8* s = nullptr;
  return FcPatternGetString(p, object, index, &s) == FcResultMatch ? reinterpret_cast<char*>(s) : "";
}

// Family names compare the way fontconfig compares them: ignoring case and blanks.
bool same_name(const FcChar8* a, const FcChar8* b) {
  auto skip = [](const FcChar8*& p) { while (*p == ' ') ++p; };
  for (;;) {
    skip(a);
    skip(b);
    if (!*a || !*b) return !*a && !*b;
    if (std::tolower(*a) != std::tolower(*b)) return false;
    ++a;
    ++b;
  }
}

bool loadable_format(FcPattern* p) {
  const std::string format = pattern_string(p, FC_FONTFORMAT);
  return format == "TrueType" || format == "CFF";
}

bool has_family(FcPattern* p, const std::string& family) {
  FcChar8* s = nullptr;
  for (int i = 0; FcPatternGetString(p, FC_FAMILY, i, &s) == FcResultMatch; ++i)
    if (same_name(s, reinterpret_cast<const FcChar8*>(family.c_str())))
      return true;
  return false;
}

// Whether candidate `c` has the style the user asked for in `req` (weight, slant or an
// explicit style name). Italic and oblique stand in for each other: DejaVu has only Oblique.
bool style_matches(FcPattern* req, FcPattern* c) {
  int want = 0, have = 0;
  if (FcPatternGetInteger(req, FC_WEIGHT, 0, &want) == FcResultMatch) {
    if (FcPatternGetInteger(c, FC_WEIGHT, 0, &have) != FcResultMatch) have = FC_WEIGHT_REGULAR;
    if (std::abs(want - have) >= 5) return false;  // bold 200, extrabold 205, black 210
  }
  if (FcPatternGetInteger(req, FC_SLANT, 0, &want) == FcResultMatch) {
    if (FcPatternGetInteger(c, FC_SLANT, 0, &have) != FcResultMatch) have = FC_SLANT_ROMAN;
    if ((want == FC_SLANT_ROMAN) != (have == FC_SLANT_ROMAN)) return false;
  }
  FcChar8* want_style = nullptr;
  if (FcPatternGetString(req, FC_STYLE, 0, &want_style) == FcResultMatch) {
    FcChar8* s = nullptr;
    bool found = false;
    for (int i = 0; !found && FcPatternGetString(c, FC_STYLE, i, &s) == FcResultMatch; ++i)
      found = same_name(s, want_style);
    if (!found) return false;
  }
  return true;
}

bool is_generic_family(const std::string& family) {
  const std::string l = lower(family);
  return l == "sans-serif" || l == "sans" || l == "serif" || l == "monospace" || l == "mono" ||
         l == "cursive" || l == "fantasy" || l == "system-ui";
}

struct FcPatternDeleter { void operator()(FcPattern* p) const { FcPatternDestroy(p); } };
struct FcFontSetDeleter { void operator()(FcFontSet* s) const { FcFontSetDestroy(s); } };
using PatternPtr = std::unique_ptr<FcPattern, FcPatternDeleter>;

Font load_font_family(const std::string& spec) {
  FcConfig* config = fontconfig();
  PatternPtr requested(FcNameParse(reinterpret_cast<const FcChar8*>(spec.c_str())));
  if (!requested) throw FontError("cannot parse font spec '" + spec + "' (expected \"Family\" or \"Family:style\")");
  const std::string family = pattern_string(requested.get(), FC_FAMILY);
  if (family.empty()) throw FontError("font spec '" + spec + "' names no family");

  PatternPtr query(FcPatternDuplicate(requested.get()));
  FcConfigSubstitute(config, query.get(), FcMatchPattern);
  FcDefaultSubstitute(query.get());
  FcResult result = FcResultNoMatch;
  std::unique_ptr<FcFontSet, FcFontSetDeleter> sorted(FcFontSort(config, query.get(), FcFalse, nullptr, &result));
  if (!sorted || sorted->nfont == 0) throw FontError("font '" + spec + "' is not installed and fontconfig knows no fonts at all");

  const bool generic = is_generic_family(family);
  std::string closest;
  std::vector<std::string> family_styles;
  for (int i = 0; i < sorted->nfont; ++i) {
    FcPattern* c = sorted->fonts[i];
    if (!loadable_format(c)) continue;
    if (closest.empty()) closest = pattern_string(c, FC_FAMILY);
    if (!generic && !has_family(c, family)) continue;
    if (!style_matches(requested.get(), c)) {
      family_styles.push_back(pattern_string(c, FC_STYLE));
      continue;
    }
    int index = 0;
    FcPatternGetInteger(c, FC_INDEX, 0, &index);
    // The high 16 bits are the named instance of a variable font (fontconfig lists each
    // instance as a style: "Inter:bold" is instance "Bold" of the variable Inter).
    return load_font_file(pattern_string(c, FC_FILE), index & 0xFFFF, index >> 16);
  }
  if (!family_styles.empty()) {
    std::sort(family_styles.begin(), family_styles.end());
    family_styles.erase(std::unique(family_styles.begin(), family_styles.end()), family_styles.end());
    std::string list;
    for (const auto& s : family_styles) list += (list.empty() ? "" : ", ") + s;
    throw FontError("font '" + family + "' has no style matching '" + spec + "'; installed styles: " + list);
  }
  throw FontError("font '" + family + "' is not installed; closest match is '" +
                  (closest.empty() ? std::string("(none)") : closest) + "', see `geotext fonts`");
}

}  // namespace

Font load_font_file(const std::string& path, int face_index, int named_instance,
                    const std::vector<FontVariation>& variations) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw FontError("font file '" + path + "' does not exist");
  if (fs::is_directory(path, ec)) throw FontError("font file '" + path + "' is a directory");
  if (face_index < 0) throw FontError("font file '" + path + "': face index must be >= 0");

  auto impl = std::make_shared<FontImpl>();
  impl->file = fs::absolute(path, ec).lexically_normal().string();
  impl->face_index = face_index;
  if (FT_Error err = FT_Init_FreeType(&impl->library))
    throw FontError("FreeType cannot start: " + ft_error_text(err));
  if (FT_Error err = FT_New_Face(impl->library, path.c_str(), 0, &impl->face)) {
    impl->face = nullptr;
    throw FontError("font file '" + path + "' cannot be read: " + ft_error_text(err));
  }
  const long faces = impl->face->num_faces;
  if (face_index >= faces)
    throw FontError("font file '" + path + "' has " + std::to_string(faces) + " face(s); index " +
                    std::to_string(face_index) + " does not exist");
  if (face_index != 0) {
    FT_Done_Face(impl->face);
    impl->face = nullptr;
    if (FT_Error err = FT_New_Face(impl->library, path.c_str(), face_index, &impl->face)) {
      impl->face = nullptr;
      throw FontError("font file '" + path + "' face " + std::to_string(face_index) +
                      " cannot be read: " + ft_error_text(err));
    }
  }
  FT_Face f = impl->face;
  if (!FT_IS_SFNT(f) || !FT_IS_SCALABLE(f))
    throw FontError("font file '" + path + "' is not an OpenType/TrueType font (" +
                    std::string(FT_Get_Font_Format(f)) + "); use a .ttf, .otf or .ttc file");
  if (f->units_per_EM == 0) throw FontError("font file '" + path + "' has units_per_EM = 0");

  hb_blob_t* blob = hb_blob_create_from_file_or_fail(path.c_str());
  if (!blob) throw FontError("font file '" + path + "' cannot be read by HarfBuzz");
  hb_face_t* hb_face = hb_face_create(blob, unsigned(face_index));
  hb_blob_destroy(blob);
  if (hb_face_get_glyph_count(hb_face) == 0) {
    hb_face_destroy(hb_face);
    throw FontError("font file '" + path + "' face " + std::to_string(face_index) + " has no glyphs HarfBuzz can read");
  }
  impl->hb_font = hb_font_create(hb_face);
  hb_face_destroy(hb_face);
  impl->units_per_em = f->units_per_EM;
  hb_font_set_scale(impl->hb_font, impl->units_per_em, impl->units_per_em);

  impl->family = f->family_name ? f->family_name : fs::path(path).stem().string();
  impl->style = f->style_name ? f->style_name : "Regular";
  const double upem = impl->units_per_em;
  impl->ascender = f->ascender / upem;
  impl->descender = f->descender / upem;
  impl->line_height = f->height / upem;
  if (impl->ascender <= 0.0) impl->ascender = 0.8;  // broken hhea: keep the documented sign
  if (impl->descender >= 0.0) impl->descender = -0.2;
  if (impl->line_height <= 0.0) impl->line_height = impl->ascender - impl->descender;

  read_variation_axes(*impl);
  if (named_instance < 0 || size_t(named_instance) > impl->named_instances.size())
    throw FontError("font file '" + path + "' has " + std::to_string(impl->named_instances.size()) +
                    " named instance(s); instance " + std::to_string(named_instance) + " does not exist");
  if (named_instance > 0) {
    const FontNamedInstance& instance = impl->named_instances[size_t(named_instance) - 1];
    apply_variations(*impl, instance.coordinates);
    if (!instance.name.empty()) impl->style = instance.name;
  }
  if (!variations.empty()) apply_variations(*impl, variations);
  return Font(std::move(impl));
}

namespace {

Font resolve_font(const std::string& spec) {
  if (spec.empty()) {
    try {
      return load_font_family(kDefaultFontFamily);
    } catch (const FontError&) {
      try {
        return load_font_family(kFallbackFontFamily);
      } catch (const FontError&) {
        throw FontError(std::string("neither the default font '") + kDefaultFontFamily + "' nor '" +
                        kFallbackFontFamily + "' is installed (Debian: apt-get install fonts-liberation2 fonts-dejavu-core)");
      }
    }
  }
  // A path, possibly with a face index: "x.ttc:1" or "x.ttc#1".
  std::string path = spec;
  int index = 0;
  const size_t sep = spec.find_last_of(":#");
  if (sep != std::string::npos && sep + 1 < spec.size() &&
      std::all_of(spec.begin() + long(sep) + 1, spec.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    const std::string head = spec.substr(0, sep);
    if (head.find('/') != std::string::npos || ends_with_font_extension(head)) {
      path = head;
      index = spec.size() - sep - 1 > 6 ? -1 : std::stoi(spec.substr(sep + 1));
      if (index < 0) throw FontError("font spec '" + spec + "': face index is too large");
    }
  }
  if (path.find('/') != std::string::npos || ends_with_font_extension(path)) return load_font_file(path, index);
  return load_font_family(spec);
}

}  // namespace

Font load_font(const std::string& spec) {
  // Fonts are immutable, so one per spec serves every caller: the editor re-shapes on each
  // keystroke and must not re-run fontconfig and reopen the file each time.
  static std::mutex mutex;
  static std::map<std::string, Font> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(spec); it != cache.end()) return it->second;
  }
  Font font = resolve_font(spec);
  std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(spec, font).first->second;
}

Font load_font(const std::string& spec, const std::vector<FontVariation>& variations) {
  const Font base = load_font(spec);
  if (variations.empty()) return base;
  static std::mutex mutex;
  static std::map<std::string, Font> cache;
  const std::string key = spec + "\n" + format_font_variations(variations);
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  // A face of its own: FreeType keeps one set of axis values per face, and the cached base
  // face must stay at its instance for everyone else.
  std::vector<FontVariation> values = base.variations();
  for (const FontVariation& v : variations) {
    auto it = std::find_if(values.begin(), values.end(), [&](auto& a) { return a.axis == v.axis; });
    if (it != values.end()) it->value = v.value;
    else values.push_back(v);  // not an axis of the font: apply_variations names the axes it has
  }
  Font font = load_font_file(base.file(), base.face_index(), 0, values);
  std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(key, font).first->second;
}

std::vector<FontFamily> list_font_families() {
  FcConfig* config = fontconfig();
  PatternPtr all(FcPatternCreate());
  FcObjectSet* objects =
      FcObjectSetBuild(FC_FAMILY, FC_STYLE, FC_FILE, FC_INDEX, FC_FONTFORMAT, FC_VARIABLE, nullptr);
  std::unique_ptr<FcFontSet, FcFontSetDeleter> set(FcFontList(config, all.get(), objects));
  FcObjectSetDestroy(objects);
  std::map<std::string, std::vector<std::tuple<std::string, std::string, int, int>>> by_family;
  std::map<std::string, std::vector<std::pair<std::string, int>>> variable_faces;
  for (int i = 0; set && i < set->nfont; ++i) {
    FcPattern* p = set->fonts[i];
    if (!loadable_format(p)) continue;
    const std::string family = pattern_string(p, FC_FAMILY);
    if (family.empty()) continue;
    int index = 0;
    FcPatternGetInteger(p, FC_INDEX, 0, &index);
    FcBool variable = FcFalse;
    FcPatternGetBool(p, FC_VARIABLE, 0, &variable);
    if (variable) {  // the whole design space; its named instances come as their own styles
      variable_faces[family].emplace_back(pattern_string(p, FC_FILE), index & 0xFFFF);
      continue;
    }
    by_family[family].emplace_back(pattern_string(p, FC_STYLE), pattern_string(p, FC_FILE),
                                   index & 0xFFFF, index >> 16);
  }
  for (const auto& [family, faces] : variable_faces) by_family[family];
  std::vector<FontFamily> out;
  for (auto& [family, faces] : by_family) {
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    FontFamily fam;
    fam.family = family;
    for (const auto& [style, file, index, instance] : faces) {
      fam.styles.push_back(style);
      fam.files.push_back(file);
      fam.face_indices.push_back(index);
      fam.named_instances.push_back(instance);
    }
    if (auto it = variable_faces.find(family); it != variable_faces.end()) {
      std::sort(it->second.begin(), it->second.end());
      it->second.erase(std::unique(it->second.begin(), it->second.end()), it->second.end());
      for (const auto& [file, index] : it->second) {
        fam.variable_files.push_back(file);
        fam.variable_face_indices.push_back(index);
      }
    }
    out.push_back(std::move(fam));
  }
  return out;
}

}  // namespace geotext
