// SVG to logo contours: libxml2 reads the XML, svgpp walks the document (basic shapes as
// paths, relative and shorthand commands made absolute, arcs as cubic Béziers, transforms
// as matrices, style="" parsed), and one context keeps a stack of the inherited state.
#include "core/logo/read_svg_logo.h"

#include <libxml/parser.h>

#include <svgpp/policy/xml/libxml2.hpp>
#include <svgpp/svgpp.hpp>

#include <algorithm>
#include <array>
#include <cstring>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <type_traits>

#include "core/base/errors.h"
#include "core/logo/orient_filled_paths.h"

namespace geotext {
namespace {

namespace tag = svgpp::tag;

// SVG's [a b c d e f]: x' = a x + c y + e, y' = b x + d y + f.
using Affine = std::array<double, 6>;
constexpr Affine kIdentity{1, 0, 0, 1, 0, 0};

Affine compose(const Affine& outer, const Affine& inner) {  // outer(inner(p))
  const auto& o = outer;
  const auto& i = inner;
  return {o[0] * i[0] + o[2] * i[1], o[1] * i[0] + o[3] * i[1],
          o[0] * i[2] + o[2] * i[3], o[1] * i[2] + o[3] * i[3],
          o[0] * i[4] + o[2] * i[5] + o[4], o[1] * i[4] + o[3] * i[5] + o[5]};
}

// A message svgpp carries up the element stack: svgpp adds the XML element it occurred in.
struct SvgValueError : svgpp::exception_base {
  explicit SvgValueError(std::string m) : message(std::move(m)) {}
  const char* what() const noexcept override { return message.c_str(); }
  std::string message;
};

// Swallows path events: re-running svgpp's grammar on bad path data finds where it stops.
struct DiscardPath {
  template <class... A> void path_move_to(A...) {}
  template <class... A> void path_line_to(A...) {}
  template <class... A> void path_line_to_ortho(A...) {}
  template <class... A> void path_cubic_bezier_to(A...) {}
  template <class... A> void path_quadratic_bezier_to(A...) {}
  template <class... A> void path_elliptical_arc_to(A...) {}
  void path_close_subpath() {}
  void path_exit() {}
};

std::string excerpt(std::string s) {
  const size_t b = s.find_first_not_of(" \t\r\n,");
  s = b == std::string::npos ? std::string() : s.substr(b);
  const size_t e = s.find_last_not_of(" \t\r\n");
  s = e == std::string::npos ? std::string() : s.substr(0, e + 1);
  if (s.size() > 24) s = s.substr(0, 24) + "...";
  return s;
}

// Where svgpp's own path grammar stops on `d` ("" when it stops at the end).
std::string path_data_rest(const std::string& d) {
  using Grammar = svgpp::path_data_grammar<const char*, DiscardPath, double,
                                           svgpp::policy::path_events::forward_to_method<DiscardPath>>;
  static const Grammar grammar;
  DiscardPath sink;
  const char* it = d.data();
  const char* end = d.data() + d.size();
  boost::spirit::qi::phrase_parse(it, end, grammar(boost::phoenix::ref(sink)),
                                  typename Grammar::skipper_type());
  return std::string(it, end);
}

// svgpp's policy, but what a logo does not need is skipped rather than refused: elements and
// attributes svgpp does not know (SVG 2, editors' own), elements where SVG 1.1 does not
// expect them, and CSS properties it does not know (Inkscape's
// "-inkscape-font-specification" in style="").
template <class Context>
struct LogoErrorPolicy : svgpp::policy::error::raise_exception<Context> {
  template <class XMLElement, class ElementName>
  static bool unknown_element(const Context&, const XMLElement&, const ElementName&) {
    return true;
  }
  template <class XMLElement>
  static bool unexpected_element(const Context&, const XMLElement&) {
    return true;
  }
  template <class XMLAttribute, class AttributeName, class Source>
  static bool unknown_attribute(const Context&, const XMLAttribute&, const AttributeName&, Source) {
    return true;
  }
  template <class XMLAttribute, class AttributeName, class NamespaceId, class Source>
  static bool unknown_attribute(const Context&, const XMLAttribute&, const AttributeName&,
                                NamespaceId, Source) {
    return true;
  }
  template <class AttributeTag, class AttributeValue>
  [[noreturn]] static bool parse_failed(const Context&, AttributeTag, const AttributeValue& value) {
    const std::string text(boost::begin(value), boost::end(value));
    if constexpr (std::is_same_v<AttributeTag, tag::attribute::d>) {
      const std::string rest = excerpt(path_data_rest(text));
      throw SvgValueError("bad path data at '" + (rest.empty() ? excerpt(text) : rest) + "'");
    }
    throw SvgValueError(std::string("bad ") + svgpp::attribute_name<char>::get<AttributeTag>() +
                        " '" + excerpt(text) + "'");
  }
  template <class AttributeTag>
  [[noreturn]] static bool negative_value(const Context&, AttributeTag) {
    throw SvgValueError(std::string("negative ") + svgpp::attribute_name<char>::get<AttributeTag>());
  }
  template <class AttributeTag>
  [[noreturn]] static bool required_attribute_not_found(const Context&, AttributeTag) {
    throw SvgValueError(std::string("missing ") + svgpp::attribute_name<char>::get<AttributeTag>());
  }
};

// The inherited state of the element being read, and the outline it has drawn so far.
struct ElementState {
  Affine parent_ctm = kIdentity;  // user space of the parent to the document's
  Affine own = kIdentity;         // this element's transform="" (it may come after d="")
  bool filled = true;             // fill: SVG's initial value is black
  FillRule rule = FillRule::NonZero;
  bool hidden = false;            // display="none" here or above
  std::vector<Contour> contours;  // in this element's user space
  Affine ctm() const { return compose(parent_ctm, own); }
};

class LogoContext {
 public:
  LogoContext() { stack_.emplace_back(); }

  std::vector<FilledPath> paths;  // one per filled element, y up

  template <class ElementTag> void on_enter_element(ElementTag) {
    ElementState child;
    const ElementState& parent = stack_.back();
    child.parent_ctm = parent.ctm();
    child.filled = parent.filled;
    child.rule = parent.rule;
    child.hidden = parent.hidden;
    stack_.push_back(std::move(child));
  }

  void on_exit_element() {
    ElementState s = std::move(stack_.back());
    stack_.pop_back();
    finish_subpath(s);
    if (!s.filled || s.hidden || s.contours.empty()) return;
    const Affine m = s.ctm();
    FilledPath path;
    path.rule = s.rule;
    for (Contour& c : s.contours) {
      for (Segment& seg : c.segments)
        for (int k = 0; k < seg.point_count(); ++k) {
          const Vec2 p = seg.p[k];
          // The document's y grows downwards; the logo's, like an em square's, upwards.
          seg.p[k] = Vec2(m[0] * p.x + m[2] * p.y + m[4], -(m[1] * p.x + m[3] * p.y + m[5]));
        }
      path.contours.push_back(std::move(c));
    }
    paths.push_back(std::move(path));
  }

  void transform_matrix(const boost::array<double, 6>& m) {
    std::copy(m.begin(), m.end(), stack_.back().own.begin());
  }

  void set(tag::attribute::fill, tag::value::none) { stack_.back().filled = false; }
  void set(tag::attribute::fill, tag::value::inherit) {}
  template <class... A> void set(tag::attribute::fill, A&&...) { stack_.back().filled = true; }
  void set(tag::attribute::fill_rule, tag::value::nonzero) { stack_.back().rule = FillRule::NonZero; }
  void set(tag::attribute::fill_rule, tag::value::evenodd) { stack_.back().rule = FillRule::EvenOdd; }
  void set(tag::attribute::fill_rule, tag::value::inherit) {}
  void set(tag::attribute::display, tag::value::none) { stack_.back().hidden = true; }
  template <class... A> void set(tag::attribute::display, A&&...) {}

  void path_move_to(double x, double y, tag::coordinate::absolute) {
    ElementState& s = stack_.back();
    finish_subpath(s);
    start_ = current_ = Vec2(x, y);
    open_ = true;
  }
  void path_line_to(double x, double y, tag::coordinate::absolute) {
    add({SegmentKind::Line, {current_, Vec2(x, y)}});
  }
  void path_quadratic_bezier_to(double x1, double y1, double x, double y, tag::coordinate::absolute) {
    add({SegmentKind::Quadratic, {current_, Vec2(x1, y1), Vec2(x, y)}});
  }
  void path_cubic_bezier_to(double x1, double y1, double x2, double y2, double x, double y,
                            tag::coordinate::absolute) {
    add({SegmentKind::Cubic, {current_, Vec2(x1, y1), Vec2(x2, y2), Vec2(x, y)}});
  }
  void path_close_subpath() {
    finish_subpath(stack_.back());
    current_ = start_;  // a command after Z starts its subpath where the last one started
  }
  void path_exit() { finish_subpath(stack_.back()); }

 private:
  void add(Segment seg) {
    if (!open_) {  // drawing after Z without an M
      start_ = current_;
      open_ = true;
    }
    const Vec2 end = seg.end();
    bool degenerate = true;
    for (int k = 1; k < seg.point_count(); ++k) degenerate = degenerate && seg.p[k] == seg.p[0];
    if (!degenerate) segments_.push_back(seg);
    current_ = end;
  }

  // Closes the open subpath (SVG fills an open subpath as if closed) into the element.
  void finish_subpath(ElementState& s) {
    if (open_ && !segments_.empty()) {
      // An end that misses the start by rounding only (an arc's computed end point) is
      // moved onto it: a closing line that short would be a degenerate outline piece.
      double scale = 1.0;
      for (const Segment& seg : segments_)
        for (int k = 0; k < seg.point_count(); ++k)
          scale = std::max({scale, std::abs(seg.p[k].x), std::abs(seg.p[k].y)});
      if (glm::length(current_ - start_) <= 1e-9 * scale) {
        Segment& last = segments_.back();
        last.p[last.point_count() - 1] = start_;
      } else {
        segments_.push_back({SegmentKind::Line, {current_, start_}});
      }
      Contour c;
      c.segments = std::move(segments_);
      s.contours.push_back(std::move(c));
    }
    segments_.clear();
    open_ = false;
  }

  std::vector<ElementState> stack_;
  std::vector<Segment> segments_;  // the open subpath
  Vec2 start_{0.0}, current_{0.0};
  bool open_ = false;
};

// Path data as svgpp's no_shorthands policy gives it, with arcs as cubic Béziers too.
struct LogoPathPolicy : svgpp::policy::path::no_shorthands {
  static const bool arc_as_cubic_bezier = true;
};

using ProcessedElements =
    boost::mpl::set<tag::element::svg, tag::element::g, tag::element::a,
                    tag::element::path, tag::element::rect, tag::element::circle,
                    tag::element::ellipse, tag::element::line, tag::element::polyline,
                    tag::element::polygon>::type;

using ProcessedAttributes = boost::mpl::insert<
    boost::mpl::insert<
        boost::mpl::insert<
            boost::mpl::insert<svgpp::traits::shapes_attributes_by_element,
                               tag::attribute::transform>::type,
            tag::attribute::fill>::type,
        tag::attribute::fill_rule>::type,
    tag::attribute::display>::type;

using Traversal =
    svgpp::document_traversal<svgpp::processed_elements<ProcessedElements>,
                              svgpp::processed_attributes<ProcessedAttributes>,
                              svgpp::path_policy<LogoPathPolicy>,
                              svgpp::error_policy<LogoErrorPolicy<LogoContext>>>;

// "<path> 3 (line 7)": the element by its name, its rank among the document's elements of
// that name, and its line.
std::string describe_element(const xmlNode* node) {
  const char* name = reinterpret_cast<const char*>(node->name);
  int rank = 0;
  bool found = false;
  // Document order, depth first, without recursion (a deep document must not overflow).
  const xmlNode* root = xmlDocGetRootElement(node->doc);
  for (const xmlNode* n = root; n && !found;) {
    if (n->type == XML_ELEMENT_NODE && std::strcmp(reinterpret_cast<const char*>(n->name), name) == 0) ++rank;
    if (n == node) {
      found = true;
      break;
    }
    if (n->children && n->type == XML_ELEMENT_NODE) {
      n = n->children;
      continue;
    }
    while (n && !n->next && n != root) n = n->parent;
    n = (n && n != root) ? n->next : nullptr;
  }
  std::string s = "<" + std::string(name) + ">";
  if (found) s += " " + std::to_string(rank);
  s += " (line " + std::to_string(xmlGetLineNo(node)) + ")";
  return s;
}

// The tight bounds of a segment along one axis: its ends and the zeros of its derivative.
void extend_bounds(const Segment& s, int axis, double& lo, double& hi) {
  auto at = [&](double t) {
    const double u = 1.0 - t;
    const auto& p = s.p;
    if (s.kind == SegmentKind::Quadratic) return u * u * p[0][axis] + 2 * u * t * p[1][axis] + t * t * p[2][axis];
    return u * u * u * p[0][axis] + 3 * u * u * t * p[1][axis] + 3 * u * t * t * p[2][axis] + t * t * t * p[3][axis];
  };
  auto take = [&](double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  take(s.p[0][axis]);
  take(s.end()[axis]);
  auto inner = [&](double t) {
    if (t > 0.0 && t < 1.0) take(at(t));
  };
  if (s.kind == SegmentKind::Quadratic) {
    const double d = s.p[0][axis] - 2 * s.p[1][axis] + s.p[2][axis];
    if (d != 0.0) inner((s.p[0][axis] - s.p[1][axis]) / d);
  } else if (s.kind == SegmentKind::Cubic) {
    // B'(t)/3 = a t^2 + b t + c.
    const double p0 = s.p[0][axis], p1 = s.p[1][axis], p2 = s.p[2][axis], p3 = s.p[3][axis];
    const double a = -p0 + 3 * p1 - 3 * p2 + p3, b = 2 * (p0 - 2 * p1 + p2), c = p1 - p0;
    if (std::abs(a) < 1e-14 * (std::abs(b) + std::abs(c) + 1e-300)) {
      if (b != 0.0) inner(-c / b);
    } else {
      const double disc = b * b - 4 * a * c;
      if (disc >= 0.0) {
        const double r = std::sqrt(disc);
        inner((-b + r) / (2 * a));
        inner((-b - r) / (2 * a));
      }
    }
  }
}

struct DocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
struct ParserFree {
  void operator()(xmlParserCtxt* c) const { xmlFreeParserCtxt(c); }
};

}  // namespace

SvgLogo parse_svg_logo(const std::string& svg_text, const std::string& what) {
  static const bool init = (xmlInitParser(), true);  // once, before any thread parses
  (void)init;
  std::unique_ptr<xmlParserCtxt, ParserFree> parser(xmlNewParserCtxt());
  if (!parser) throw IoError(what + ": cannot start the XML parser");
  // No network, no entity substitution, no messages on stderr: errors come back here.
  const int flags = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING;
  std::unique_ptr<xmlDoc, DocFree> doc(xmlCtxtReadMemory(
      parser.get(), svg_text.data(), static_cast<int>(svg_text.size()), nullptr, nullptr, flags));
  if (!doc) {
    const xmlError* e = xmlCtxtGetLastError(parser.get());
    std::string msg = e && e->message ? e->message : "not well-formed XML";
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    throw IoError(what + ":" + (e ? std::to_string(e->line) + ":" : "") + " not an SVG file: " + msg);
  }
  xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!root || std::strcmp(reinterpret_cast<const char*>(root->name), "svg") != 0)
    throw InputError(what + ": not an SVG file (the root element is not <svg>)");

  LogoContext context;
  try {
    Traversal::load_document(root, context);
  } catch (const svgpp::exception_base& e) {
    std::string where;
    if (const auto* node = boost::get_error_info<
            boost::error_info<tag::error_info::xml_element, xmlNode*>>(e))
      where = describe_element(*node) + ": ";
    throw InputError(what + ": " + where + e.what());
  } catch (const std::exception& e) {  // boost's own (a bad number, a bad cast)
    throw InputError(what + ": " + e.what());
  }

  SvgLogo logo;
  logo.filled_shapes = static_cast<int>(context.paths.size());
  logo.contours = orient_filled_paths(std::move(context.paths));
  if (logo.contours.empty()) throw InputError(what + " has no filled shapes");
  logo.min = Vec2(std::numeric_limits<double>::infinity());
  logo.max = -logo.min;
  for (const Contour& c : logo.contours)
    for (const Segment& s : c.segments) {
      for (int k = 0; k < s.point_count(); ++k)
        if (!std::isfinite(s.p[k].x) || !std::isfinite(s.p[k].y))
          throw InputError(what + ": a shape has a coordinate that is not a finite number");
      for (int axis = 0; axis < 2; ++axis) extend_bounds(s, axis, logo.min[axis], logo.max[axis]);
    }
  return logo;
}

SvgLogo read_svg_logo(const std::filesystem::path& file) {
  const std::string what = file.filename().string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw IoError(file.string() + " is a folder, not an SVG file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError("cannot open logo " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError("cannot read logo " + file.string());
  return parse_svg_logo(text.str(), what);
}

}  // namespace geotext
