// `geotext outline`: shape a text and print its glyph outlines (text, JSON) or draw them
// as an SVG, so the font stage can be inspected without the rest of the pipeline.
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/base/errors.h"
#include "core/font/font.h"
#include "core/font/shape_text.h"
#include "core/project/project.h"
#include "editor/cli/verb.h"

namespace geotext::cli {
namespace {

const char* kind_name(SegmentKind k) {
  return k == SegmentKind::Line ? "line" : k == SegmentKind::Quadratic ? "quadratic" : "cubic";
}

nlohmann::json point(const Vec2& p) { return nlohmann::json::array({p.x, p.y}); }

nlohmann::json run_json(const std::string& text, const Font& font, const GlyphRun& run) {
  nlohmann::json out;
  out["text"] = text;
  out["font"] = {{"family", font.family()}, {"style", font.style()}, {"file", font.file()},
                 {"face_index", font.face_index()}, {"units_per_em", font.units_per_em()}};
  if (!font.variations().empty()) out["font"]["variations"] = variations_json(font.variations());
  out["right_to_left"] = run.right_to_left;
  out["width"] = run.width;
  out["ascender"] = run.ascender;
  out["descender"] = run.descender;
  out["line_height"] = run.line_height;
  out["lines"] = nlohmann::json::array();
  for (const TextLine& l : run.lines)
    out["lines"].push_back({{"first_glyph", l.first_glyph}, {"glyph_count", l.glyph_count},
                            {"width", l.width}, {"right_to_left", l.right_to_left}});
  out["missing"] = run.missing;
  out["glyphs"] = nlohmann::json::array();
  for (const ShapedGlyph& g : run.glyphs) {
    nlohmann::json jg{{"glyph_id", g.glyph_id}, {"cluster", g.cluster}, {"text", g.text}, {"line", g.line},
                      {"pen", point(g.pen)}, {"advance", point(g.advance)},
                      {"bbox", {{"min", point(g.outline.min)}, {"max", point(g.outline.max)}}},
                      {"contours", nlohmann::json::array()}};
    for (const Contour& c : g.outline.contours) {
      nlohmann::json jc{{"winding", c.winding}, {"signed_area", c.signed_area}, {"segments", nlohmann::json::array()}};
      for (const Segment& s : c.segments) {
        nlohmann::json pts = nlohmann::json::array();
        for (int k = 0; k < s.point_count(); ++k) pts.push_back(point(s.p[size_t(k)]));
        jc["segments"].push_back({{"kind", kind_name(s.kind)}, {"points", std::move(pts)}});
      }
      jg["contours"].push_back(std::move(jc));
    }
    out["glyphs"].push_back(std::move(jg));
  }
  return out;
}

// SVG user units: 1000 per em, y flipped (SVG y grows downwards, the em plane's upwards).
constexpr double kSvgScale = 1000.0;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v == 0.0 ? 0.0 : v);  // no "-0.00"
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

// Where a glyph's origin is drawn: lines one line height apart, downwards.
Vec2 drawn_pen(const GlyphRun& run, const ShapedGlyph& g) { return g.pen - Vec2(0.0, g.line * run.line_height); }

std::string svg_document(const GlyphRun& run) {
  const double last_line = double(std::max<size_t>(run.lines.size(), 1) - 1) * run.line_height;
  double x0 = 0.0, x1 = run.width, y0 = run.descender - last_line, y1 = run.ascender;
  for (const ShapedGlyph& g : run.glyphs) {
    if (g.outline.contours.empty()) continue;
    const Vec2 o = drawn_pen(run, g);
    x0 = std::min(x0, o.x + g.outline.min.x);
    x1 = std::max(x1, o.x + g.outline.max.x);
    y0 = std::min(y0, o.y + g.outline.min.y);
    y1 = std::max(y1, o.y + g.outline.max.y);
  }
  const double margin = 0.1;
  x0 -= margin, x1 += margin, y0 -= margin, y1 += margin;
  const double w = (x1 - x0) * kSvgScale, h = (y1 - y0) * kSvgScale;
  auto X = [](double x) { return num(x * kSvgScale); };
  auto Y = [](double y) { return num(-y * kSvgScale); };
  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << X(x0) << ' ' << Y(y1) << ' ' << num(w) << ' '
      << num(h) << "\" width=\"" << num(w * 0.2) << "\" height=\"" << num(h * 0.2) << "\">\n"
      << "  <rect x=\"" << X(x0) << "\" y=\"" << Y(y1) << "\" width=\"" << num(w) << "\" height=\"" << num(h)
      << "\" fill=\"white\"/>\n"
      << "  <line x1=\"" << X(x0) << "\" y1=\"0\" x2=\"" << X(x1) << "\" y2=\"0\" stroke=\"#9ab\" stroke-width=\"4\"/>\n";
  for (const ShapedGlyph& g : run.glyphs) {
    if (g.outline.contours.empty()) continue;
    std::string d;
    for (const Contour& c : g.outline.contours) {
      const Vec2 o = drawn_pen(run, g);
      d += "M" + X(o.x + c.segments.front().p[0].x) + " " + Y(o.y + c.segments.front().p[0].y);
      for (const Segment& s : c.segments) {
        d += s.kind == SegmentKind::Line ? " L" : s.kind == SegmentKind::Quadratic ? " Q" : " C";
        for (int k = 1; k < s.point_count(); ++k)
          d += (k > 1 ? " " : "") + X(o.x + s.p[size_t(k)].x) + " " + Y(o.y + s.p[size_t(k)].y);
      }
      d += " Z";
    }
    std::string label = g.text;
    for (const char* bad : {"&", "<", ">", "\"", "--"})  // keep the XML comment well-formed
      for (size_t at; (at = label.find(bad)) != std::string::npos;) label.replace(at, std::strlen(bad), "?");
    svg << "  <!-- glyph " << g.glyph_id << " '" << label << "' -->\n"
        << "  <path fill=\"black\" fill-rule=\"nonzero\" d=\"" << d << "\"/>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

// Temp file + rename, so an interrupted run never leaves half an SVG under the final name.
void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot write '" + path + "': " + std::strerror(errno));
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw IoError("cannot write '" + path + "': write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw IoError("cannot write '" + path + "': " + ec.message());
  }
}

int run_outline(Args& args) {
  const std::string text = args.required("--text");
  const std::string font_spec = args.value("--font").value_or("");
  std::vector<FontVariation> variations;
  if (auto v = args.value("--variation")) variations = parse_font_variations(*v);
  const bool json = args.flag("--json");
  const std::optional<std::string> svg_path = args.value("--svg");
  ShapeOptions opt;
  const std::string direction = args.value("--direction").value_or("auto");
  if (direction == "ltr") opt.direction = TextDirection::LeftToRight;
  else if (direction == "rtl") opt.direction = TextDirection::RightToLeft;
  else if (direction != "auto") throw InputError("outline: --direction must be auto, ltr or rtl, not '" + direction + "'");
  opt.script = args.value("--script").value_or("");
  opt.language = args.value("--language").value_or("");
  opt.kerning = !args.flag("--no-kerning");
  opt.ligatures = !args.flag("--no-ligatures");
  if (auto f = args.value("--features")) {
    std::stringstream ss(*f);
    for (std::string item; std::getline(ss, item, ',');) opt.features.push_back(item);
  }
  opt.allow_missing = args.flag("--allow-missing");
  args.finish();
  if (json && svg_path) throw InputError("outline: give either --json or --svg, not both");
  if (svg_path && svg_path->empty()) throw InputError("outline: --svg needs a file name");

  const Font font = load_font(font_spec, variations);
  const GlyphRun run = shape_text(font, text, opt);

  if (json) {
    std::printf("%s\n", run_json(text, font, run).dump(2).c_str());
  } else if (svg_path) {
    write_file_atomically(*svg_path, svg_document(run));
    std::printf("wrote %s: %zu glyphs, %.4f em wide, font %s %s\n", svg_path->c_str(), run.glyphs.size(),
                run.width, font.family().c_str(), font.style().c_str());
  } else {
    std::printf("font %s %s (%s)\n%zu glyphs, width %.4f em, %s\n", font.family().c_str(), font.style().c_str(),
                font.file().c_str(), run.glyphs.size(), run.width, run.right_to_left ? "right-to-left" : "left-to-right");
    for (const ShapedGlyph& g : run.glyphs) {
      int lines = 0, quads = 0, cubics = 0;
      for (const Contour& c : g.outline.contours)
        for (const Segment& s : c.segments)
          (s.kind == SegmentKind::Line ? lines : s.kind == SegmentKind::Quadratic ? quads : cubics)++;
      std::printf("  '%s' glyph %u  pen %.4f,%.4f  advance %.4f  %zu contours  %d lines %d quadratics %d cubics\n",
                  g.text.c_str(), g.glyph_id, g.pen.x, g.pen.y, g.advance.x, g.outline.contours.size(), lines,
                  quads, cubics);
    }
    for (const std::string& m : run.missing) std::printf("  missing: '%s'\n", m.c_str());
  }
  return 0;
}

}  // namespace

GEOTEXT_VERB("outline", "shape a text and print or draw its glyph outlines",
             "usage: geotext outline --text T [--font F] [--json | --svg OUT.svg] [shaping options]\n"
             "\n"
             "Shapes T with HarfBuzz (kerning, ligatures, right-to-left scripts) and prints each\n"
             "glyph's pen position, advance and outline contours in em units (em square = 1).\n"
             "Outer contours are counter-clockwise (winding +1), holes clockwise (-1), decided\n"
             "from the geometry. A character the font lacks is an error unless --allow-missing.\n"
             "\n"
             "options:\n"
             "  --text T            the text (UTF-8), required\n"
             "  --font F            family[:style] (see `geotext fonts`) or a .ttf/.otf/.ttc path\n"
             "                      (face index as x.ttc:1); default Liberation Sans, else DejaVu Sans\n"
             "  --variation V       variable-font axes, e.g. wght=700,wdth=80 (`geotext fonts` lists them)\n"
             "  --json              print the run as JSON: glyphs with contours, segments and\n"
             "                      points, winding, pen and advance (keys in docs/CLI.md)\n"
             "  --svg OUT.svg       draw the filled text (nonzero fill rule) into OUT.svg\n"
             "  --direction D       auto (default, from the script), ltr or rtl\n"
             "  --script S          ISO 15924 script tag, e.g. Latn, Arab, Hebr (default: guessed)\n"
             "  --language L        BCP 47 language tag, e.g. en, ar (default: guessed)\n"
             "  --no-kerning        turn off the kern feature\n"
             "  --no-ligatures      turn off standard ligatures (liga)\n"
             "  --features LIST     more OpenType features, comma-separated: smcp,-calt,ss01\n"
             "  --allow-missing     list missing characters instead of failing\n"
             "\n"
             "examples:\n"
             "  geotext outline --text GeoText --svg geotext.svg\n"
             "  geotext outline --text \"B\" --font \"DejaVu Sans:bold\" --json",
             &run_outline);

}  // namespace geotext::cli
