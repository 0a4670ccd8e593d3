// Shaping with HarfBuzz (hb_shape with the font's own OpenType GSUB/GPOS tables), then
// glyph outlines from FreeType. Positions are unhinted font units divided by units_per_EM.
#include "core/font/shape_text.h"

#include <fribidi.h>

#include <algorithm>
#include <map>

#include "core/base/errors.h"
#include "core/font/font_impl.h"
#include "core/font/utf8.h"

namespace geotext {

namespace {

// Characters that legitimately have no outline: a font without a glyph for them is not
// missing anything the user would see.
bool is_blank(char32_t c) {
  return c < 0x20 || c == 0x20 || c == 0x7F || c == 0x85 || c == 0xA0 || c == 0x1680 ||
         (c >= 0x2000 && c <= 0x200F) || c == 0x2028 || c == 0x2029 || c == 0x202F ||
         c == 0x205F || c == 0x2060 || c == 0x3000 || c == 0xFEFF;
}

std::vector<hb_feature_t> make_features(const ShapeOptions& opt) {
  std::vector<std::string> specs;
  if (!opt.kerning) specs.push_back("-kern");
  if (!opt.ligatures) specs.push_back("-liga");
  specs.insert(specs.end(), opt.features.begin(), opt.features.end());
  std::vector<hb_feature_t> out;
  for (const std::string& s : specs) {
    hb_feature_t f;
    if (s.empty() || !hb_feature_from_string(s.c_str(), int(s.size()), &f))
      throw InputError("'" + s + "' is not an OpenType feature setting (examples: \"smcp\", \"-liga\", \"ss01=1\")");
    out.push_back(f);
  }
  return out;
}

struct BufferDeleter { void operator()(hb_buffer_t* b) const { hb_buffer_destroy(b); } };

// One directional run of the text (UAX #9 level runs, split further where the script
// changes): bytes [begin, end) of the UTF-8, shaped in its own direction and script.
struct TextRun {
  size_t begin = 0, end = 0;
  int level = 0;  // odd: right to left
  hb_script_t script = HB_SCRIPT_COMMON;
};

// The runs of `chars` (starting at the byte offsets `bytes`) in visual order, by FriBidi's
// implementation of the Unicode bidirectional algorithm with the paragraph direction taken
// from the first strong character; `rtl_paragraph` says which it was. Characters of no
// script of their own (digits, spaces, punctuation, marks) join the run they stand in.
std::vector<TextRun> bidi_runs(const std::u32string& chars, const std::vector<size_t>& bytes,
                               size_t total_bytes, bool& rtl_paragraph) {
  const FriBidiStrIndex n = static_cast<FriBidiStrIndex>(chars.size());
  std::vector<FriBidiChar> u(chars.begin(), chars.end());
  std::vector<FriBidiCharType> types(n);
  std::vector<FriBidiBracketType> brackets(n);
  std::vector<FriBidiLevel> levels(n);
  fribidi_get_bidi_types(u.data(), n, types.data());
  fribidi_get_bracket_types(u.data(), n, types.data(), brackets.data());
  FriBidiParType base = FRIBIDI_PAR_ON;
  if (fribidi_get_par_embedding_levels_ex(types.data(), brackets.data(), n, &base, levels.data()) == 0)
    throw std::bad_alloc();  // FriBidi fails only when it cannot allocate
  rtl_paragraph = FRIBIDI_IS_RTL(base);

  hb_unicode_funcs_t* unicode = hb_unicode_funcs_get_default();
  std::vector<hb_script_t> script(n);
  for (FriBidiStrIndex i = 0; i < n; ++i) script[i] = hb_unicode_script(unicode, chars[i]);
  auto weak = [](hb_script_t s) { return s == HB_SCRIPT_COMMON || s == HB_SCRIPT_INHERITED || s == HB_SCRIPT_UNKNOWN; };
  // Weak characters take the script before them, or the one after at the start of a level run.
  for (FriBidiStrIndex i = 1; i < n; ++i)
    if (weak(script[i]) && levels[i] == levels[i - 1]) script[i] = script[i - 1];
  for (FriBidiStrIndex i = n - 1; i > 0; --i)
    if (weak(script[i - 1]) && levels[i - 1] == levels[i]) script[i - 1] = script[i];

  std::vector<TextRun> runs;
  for (FriBidiStrIndex i = 0; i < n; ++i) {
    if (runs.empty() || levels[i] != runs.back().level || script[i] != runs.back().script)
      runs.push_back({bytes[i], 0, levels[i], script[i]});
    runs.back().end = i + 1 < n ? bytes[i + 1] : total_bytes;
  }
  // UAX #9 rule L2: from the highest level down to the lowest odd one, reverse every
  // maximal sequence of runs at that level or above.
  int highest = 0, lowest_odd = 255;
  for (const TextRun& r : runs) {
    highest = std::max(highest, r.level);
    if (r.level % 2) lowest_odd = std::min(lowest_odd, r.level);
  }
  for (int level = highest; level >= lowest_odd; --level)
    for (size_t i = 0; i < runs.size();) {
      if (runs[i].level < level) {
        ++i;
        continue;
      }
      size_t j = i;
      while (j < runs.size() && runs[j].level >= level) ++j;
      std::reverse(runs.begin() + i, runs.begin() + j);
      i = j;
    }
  return runs;
}

}  // namespace

namespace {

// One line (paragraph) of the text; clusters are byte offsets into `utf8`, the line.
GlyphRun shape_line(const Font& font, std::string_view utf8, const ShapeOptions& opt) {
  const std::u32string chars = decode_utf8(utf8, "text");
  std::vector<size_t> bytes;  // where each character starts
  for (size_t i = 0, at = 0; i < chars.size(); at += encode_utf8(chars[i]).size(), ++i) bytes.push_back(at);

  // Text mixing directions, with neither a direction nor a script asked for, is shaped run by
  // run in visual order; otherwise as one run, HarfBuzz guessing what was not given.
  bool rtl_paragraph = false;
  std::vector<TextRun> runs;
  if (opt.direction == TextDirection::Auto && opt.script.empty() && !chars.empty())
    runs = bidi_runs(chars, bytes, utf8.size(), rtl_paragraph);
  if (runs.size() <= 1) runs = {TextRun{0, utf8.size(), -1, HB_SCRIPT_COMMON}};

  const std::vector<hb_feature_t> features = make_features(opt);
  const FontImpl& impl = font.impl();
  std::vector<std::unique_ptr<hb_buffer_t, BufferDeleter>> buffers;
  for (const TextRun& r : runs) {
    buffers.emplace_back(hb_buffer_create());
    hb_buffer_t* buf = buffers.back().get();
    if (!hb_buffer_allocation_successful(buf)) throw std::bad_alloc();
    hb_buffer_add_utf8(buf, utf8.data(), int(utf8.size()), unsigned(r.begin), int(r.end - r.begin));
    if (r.level >= 0) {
      hb_buffer_set_direction(buf, r.level % 2 ? HB_DIRECTION_RTL : HB_DIRECTION_LTR);
      if (r.script != HB_SCRIPT_COMMON) hb_buffer_set_script(buf, r.script);
    }
    if (opt.direction == TextDirection::LeftToRight) hb_buffer_set_direction(buf, HB_DIRECTION_LTR);
    if (opt.direction == TextDirection::RightToLeft) hb_buffer_set_direction(buf, HB_DIRECTION_RTL);
    if (!opt.script.empty()) {
      const hb_script_t script = hb_script_from_string(opt.script.c_str(), int(opt.script.size()));
      if (script == HB_SCRIPT_UNKNOWN || script == HB_SCRIPT_INVALID)
        throw InputError("'" + opt.script + "' is not an ISO 15924 script tag (examples: Latn, Arab, Hebr)");
      hb_buffer_set_script(buf, script);
    }
    if (!opt.language.empty())
      hb_buffer_set_language(buf, hb_language_from_string(opt.language.c_str(), int(opt.language.size())));
    hb_buffer_guess_segment_properties(buf);
    hb_shape(impl.hb_font, buf, features.data(), unsigned(features.size()));
  }

  // A cluster's text runs from its byte offset to the next cluster's.
  std::vector<uint32_t> starts;
  for (const auto& b : buffers) {
    unsigned count = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(b.get(), &count);
    for (unsigned i = 0; i < count; ++i) starts.push_back(info[i].cluster);
  }
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  auto cluster_text = [&](uint32_t cluster) {
    auto it = std::upper_bound(starts.begin(), starts.end(), cluster);
    const size_t end = it == starts.end() ? utf8.size() : *it;
    return std::string(utf8.substr(cluster, end - cluster));
  };

  GlyphRun run;
  run.right_to_left = runs.size() > 1 ? rtl_paragraph
                                      : HB_DIRECTION_IS_BACKWARD(hb_buffer_get_direction(buffers[0].get()));
  run.ascender = font.ascender();
  run.descender = font.descender();
  run.font_family = font.family();
  run.font_file = font.file();

  const double scale = 1.0 / impl.units_per_em;
  std::map<uint32_t, GlyphOutline> outlines;  // a glyph used twice is decomposed once
  Vec2 cursor(0.0);
  for (const auto& b : buffers) {
    unsigned count = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(b.get(), &count);
    const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(b.get(), &count);
    for (unsigned i = 0; i < count; ++i) {
      ShapedGlyph g;
      g.glyph_id = info[i].codepoint;
      g.cluster = info[i].cluster;
      g.text = cluster_text(g.cluster);
      g.pen = cursor + Vec2(pos[i].x_offset, pos[i].y_offset) * scale;
      g.advance = Vec2(pos[i].x_advance, pos[i].y_advance) * scale;
      cursor += g.advance;

      bool blank = true;
      for (char32_t c : decode_utf8(g.text)) blank = blank && is_blank(c);
      if (g.glyph_id == 0 && !blank) {
        bool listed = false;
        for (char32_t c : decode_utf8(g.text)) {
          if (is_blank(c) || font.has_glyph(c)) continue;
          const std::string ch = encode_utf8(c);
          if (std::find(run.missing.begin(), run.missing.end(), ch) == run.missing.end()) run.missing.push_back(ch);
          listed = true;
        }
        // Every character has a glyph yet the cluster maps to none: report the cluster.
        if (!listed && std::find(run.missing.begin(), run.missing.end(), g.text) == run.missing.end())
          run.missing.push_back(g.text);
      }
      // Blank and missing glyphs keep no outline: a ".notdef" box is not the user's text.
      if (opt.outlines && g.glyph_id != 0) {
        auto it = outlines.find(g.glyph_id);
        if (it == outlines.end()) it = outlines.emplace(g.glyph_id, font.glyph_outline(g.glyph_id)).first;
        g.outline = it->second;
      }
      run.glyphs.push_back(std::move(g));
    }
  }
  run.width = cursor.x;
  return run;
}

}  // namespace

GlyphRun shape_text(const Font& font, std::string_view utf8, const ShapeOptions& opt) {
  decode_utf8(utf8, "text");  // invalid UTF-8 is named by its offset in the whole text
  GlyphRun run;
  run.ascender = font.ascender();
  run.descender = font.descender();
  run.line_height = font.line_height();
  run.font_family = font.family();
  run.font_file = font.file();
  // Each line is a paragraph of its own (UAX #9 P1: a paragraph separator ends it), shaped
  // and ordered apart; "\r\n" counts as one break.
  for (size_t begin = 0; begin <= utf8.size();) {
    size_t end = std::min(utf8.find('\n', begin), utf8.size());
    const size_t next = end + 1;
    if (end > begin && utf8[end - 1] == '\r') --end;
    GlyphRun line = shape_line(font, utf8.substr(begin, end - begin), opt);
    TextLine info;
    info.first_glyph = int(run.glyphs.size());
    info.glyph_count = int(line.glyphs.size());
    info.width = line.width;
    info.right_to_left = line.right_to_left;
    for (ShapedGlyph& g : line.glyphs) {
      g.cluster += uint32_t(begin);
      g.line = int(run.lines.size());
      run.glyphs.push_back(std::move(g));
    }
    for (std::string& m : line.missing)
      if (std::find(run.missing.begin(), run.missing.end(), m) == run.missing.end())
        run.missing.push_back(std::move(m));
    if (run.lines.empty()) run.right_to_left = line.right_to_left;
    run.width = std::max(run.width, line.width);
    run.lines.push_back(info);
    begin = next;
  }

  if (!run.missing.empty() && !opt.allow_missing) {
    const std::string& first = run.missing.front();
    const std::u32string cps = decode_utf8(first);
    std::string msg = "glyph '" + first + "' (" + codepoint_name(cps.front());
    for (size_t k = 1; k < cps.size(); ++k) msg += " " + codepoint_name(cps[k]);
    msg += ") is not in '" + font.family() + "'";
    if (run.missing.size() > 1) {
      msg += "; also missing:";
      for (size_t k = 1; k < run.missing.size(); ++k) msg += " '" + run.missing[k] + "'";
    }
    throw FontError(msg + " (choose another font, see `geotext fonts`)");
  }
  return run;
}

}  // namespace geotext
