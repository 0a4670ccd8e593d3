// Stanford PLY: ascii, binary_little_endian and binary_big_endian; any scalar property
// types (char..double, int8..float64), lists with any integer count type. Vertices come
// from the x, y, z properties of element "vertex"; faces from the list "vertex_indices"
// (or "vertex_index") of element "face", or triangle strips of element "tristrips" (-1
// separates strips). Other elements and properties are read past.
#include <bit>
#include <cmath>
#include <cstring>
#include <optional>

#include "core/base/errors.h"
#include "core/mesh/mesh_readers.h"

namespace geotext {
namespace {

enum class Type { I8, U8, I16, U16, I32, U32, F32, F64 };

std::optional<Type> type_of(std::string_view s) {
  if (s == "char" || s == "int8") return Type::I8;
  if (s == "uchar" || s == "uint8") return Type::U8;
  if (s == "short" || s == "int16") return Type::I16;
  if (s == "ushort" || s == "uint16") return Type::U16;
  if (s == "int" || s == "int32") return Type::I32;
  if (s == "uint" || s == "uint32") return Type::U32;
  if (s == "float" || s == "float32") return Type::F32;
  if (s == "double" || s == "float64") return Type::F64;
  return std::nullopt;
}

size_t size_of(Type t) {
  switch (t) {
    case Type::I8: case Type::U8: return 1;
    case Type::I16: case Type::U16: return 2;
    case Type::I32: case Type::U32: case Type::F32: return 4;
    case Type::F64: return 8;
  }
  return 1;
}

bool is_integer(Type t) { return t != Type::F32 && t != Type::F64; }

struct Property {
  std::string name;
  Type type = Type::F32;        // the value type (item type for a list)
  bool list = false;
  Type count_type = Type::U8;   // lists only
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> props;
  int header_line = 0;
  size_t min_record_bytes() const {  // a list contributes at least its count
    size_t n = 0;
    for (const Property& p : props) n += p.list ? size_of(p.count_type) : size_of(p.type);
    return n;
  }
};

enum class Format { Ascii, Little, Big };

// Reads values of any type from the body, bounds-checked; ascii tracks the line number.
class Body {
 public:
  Body(std::string_view data, Format format, const std::string& source, int first_line)
      : data_(data), format_(format), source_(source), line_(first_line) {}

  size_t remaining() const { return data_.size() - pos_; }

  double read(Type t, const char* what) {
    if (format_ == Format::Ascii) return read_ascii(t, what);
    size_t n = size_of(t);
    if (remaining() < n)
      throw IoError(source_ + ": binary PLY ends in the middle of " + what + " (truncated file)");
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    if ((format_ == Format::Big) != (std::endian::native == std::endian::big))
      for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Type::I8: { int8_t v; std::memcpy(&v, b, 1); return v; }
      case Type::U8: return b[0];
      case Type::I16: { int16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::U16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::I32: { int32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::U32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::F32: { float v; std::memcpy(&v, b, 4); return v; }
      case Type::F64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }

  // The line of the next value (ascii), 0 for binary.
  int line() {
    if (format_ != Format::Ascii) return 0;
    skip_space();
    return line_;
  }
  std::string where() {
    return format_ == Format::Ascii ? text_scan::at_line(source_, line()) : source_;
  }

 private:
  void skip_space() {
    while (pos_ < data_.size()) {
      char c = data_[pos_];
      if (c != ' ' && c != '\t' && c != '\r' && c != '\n') break;
      if (c == '\n') ++line_;
      ++pos_;
    }
  }

  double read_ascii(Type t, const char* what) {
    skip_space();
    size_t end = pos_;
    while (end < data_.size() && data_[end] != ' ' && data_[end] != '\t' && data_[end] != '\r' &&
           data_[end] != '\n')
      ++end;
    if (end == pos_)
      throw IoError(source_ + ": ascii PLY ends in the middle of " + what + " (truncated file)");
    std::string_view tok = data_.substr(pos_, end - pos_);
    pos_ = end;
    double v = 0;
    if (is_integer(t)) {
      long long i = 0;
      if (!text_scan::parse_int(tok, i))
        throw IoError(where() + ": " + what + " " + text_scan::quoted(tok) + " is not an integer");
      v = static_cast<double>(i);
    } else if (!text_scan::parse_double(tok, v)) {
      throw IoError(where() + ": " + what + " " + text_scan::quoted(tok) + " is not a number");
    }
    return v;
  }

  std::string_view data_;
  Format format_;
  const std::string& source_;
  size_t pos_ = 0;
  int line_;
};

}  // namespace

PolygonSoup read_ply(std::string_view bytes, const std::string& source) {
  using namespace text_scan;
  // Header: text lines up to "end_header".
  size_t end = bytes.find("end_header");
  if (bytes.substr(0, 3) != "ply" || (bytes.size() > 3 && bytes[3] != '\n' && bytes[3] != '\r'))
    throw IoError(source + ": not a PLY file (it must start with the line 'ply')");
  if (end == std::string_view::npos)
    throw IoError(source + ": PLY header has no 'end_header' line (truncated or not a PLY file)");
  size_t body_start = bytes.find('\n', end);
  body_start = body_start == std::string_view::npos ? bytes.size() : body_start + 1;
  Lines lines(bytes.substr(0, body_start));
  std::string_view line;
  lines.next(line);  // "ply"
  std::optional<Format> format;
  std::vector<Element> elements;
  while (lines.next(line)) {
    auto tok = tokens(line, false);
    const std::string here = at_line(source, lines.number());
    if (tok.empty()) continue;
    if (tok[0] == "end_header") break;
    if (tok[0] == "comment" || tok[0] == "obj_info") continue;
    if (tok[0] == "format") {
      if (tok.size() < 3) throw IoError(here + ": format line needs a format and a version");
      if (tok[1] == "ascii") format = Format::Ascii;
      else if (tok[1] == "binary_little_endian") format = Format::Little;
      else if (tok[1] == "binary_big_endian") format = Format::Big;
      else throw IoError(here + ": unknown PLY format " + quoted(tok[1]));
    } else if (tok[0] == "element") {
      long long count = 0;
      if (tok.size() < 3 || !parse_int(tok[2], count) || count < 0)
        throw IoError(here + ": element line needs a name and a count");
      elements.push_back({std::string(tok[1]), count, {}, lines.number()});
    } else if (tok[0] == "property") {
      if (elements.empty()) throw IoError(here + ": property before any element");
      Property p;
      if (tok.size() >= 5 && tok[1] == "list") {
        auto ct = type_of(tok[2]), it = type_of(tok[3]);
        if (!ct || !it) throw IoError(here + ": unknown list property types");
        if (!is_integer(*ct)) throw IoError(here + ": list count type must be an integer type");
        p = {std::string(tok[4]), *it, true, *ct};
      } else if (tok.size() >= 3 && tok[1] != "list") {
        auto t = type_of(tok[1]);
        if (!t) throw IoError(here + ": unknown property type " + quoted(tok[1]));
        p = {std::string(tok[2]), *t, false, Type::U8};
      } else {
        throw IoError(here + ": malformed property line");
      }
      elements.back().props.push_back(p);
    } else {
      throw IoError(here + ": unknown PLY header keyword " + quoted(tok[0]));
    }
  }
  if (!format) throw IoError(source + ": PLY header has no format line");

  PolygonSoup soup;
  Body body(bytes.substr(body_start), *format, source, lines.number() + 1);
  std::vector<long long> poly;
  long long face_no = 0;
  for (const Element& el : elements) {
    // Before allocating anything from the declared count, check the bytes exist: a binary
    // record needs min_record_bytes(), an ascii one at least one character per value.
    const size_t per = *format == Format::Ascii ? std::max<size_t>(1, el.props.size())
                                                : std::max<size_t>(1, el.min_record_bytes());
    if (static_cast<unsigned long long>(el.count) > body.remaining() / per)
      throw IoError(at_line(source, el.header_line) + ": header declares " +
                    std::to_string(el.count) + " " + el.name + " elements (at least " +
                    std::to_string(per) + " bytes each) but only " +
                    std::to_string(body.remaining()) + " bytes follow; truncated file");
    const bool is_vertex = el.name == "vertex";
    const bool is_face = el.name == "face";
    const bool is_strip = el.name == "tristrips";
    int ix = -1, iy = -1, iz = -1, ilist = -1;
    for (int i = 0; i < static_cast<int>(el.props.size()); ++i) {
      const Property& p = el.props[i];
      if (is_vertex && !p.list) {
        if (p.name == "x") ix = i;
        if (p.name == "y") iy = i;
        if (p.name == "z") iz = i;
      }
      if ((is_face || is_strip) && p.list &&
          (p.name == "vertex_indices" || p.name == "vertex_index"))
        ilist = i;
    }
    if (is_vertex && (ix < 0 || iy < 0 || iz < 0))
      throw IoError(at_line(source, el.header_line) +
                    ": element vertex lacks one of the scalar properties x, y, z");
    if ((is_face || is_strip) && ilist < 0)
      throw IoError(at_line(source, el.header_line) + ": element " + el.name +
                    " has no list property vertex_indices");
    if (is_vertex) soup.points.reserve(soup.points.size() + el.count);
    if (is_face) {  // triangles, mostly
      soup.corners.reserve(soup.corners.size() + 3 * el.count);
      soup.starts.reserve(soup.starts.size() + el.count);
      soup.lines.reserve(soup.lines.size() + el.count);
    }
    for (long long r = 0; r < el.count; ++r) {
      Vec3 p(0);
      for (int i = 0; i < static_cast<int>(el.props.size()); ++i) {
        const Property& prop = el.props[i];
        if (!prop.list) {
          double v = body.read(prop.type, "a property value");
          if (i == ix) p.x = v;
          if (i == iy) p.y = v;
          if (i == iz) p.z = v;
          continue;
        }
        const int list_line = body.line();
        // Only an error message needs the place as text: not built for every face.
        auto at = [&] { return *format == Format::Ascii ? at_line(source, list_line) : source; };
        double n = body.read(prop.count_type, "a list count");
        if (n < 0) throw IoError(at() + ": negative list length");
        if (static_cast<unsigned long long>(n) >
            body.remaining() / (*format == Format::Ascii ? 1 : size_of(prop.type)))
          throw IoError(at() + ": list of " + std::to_string(static_cast<long long>(n)) +
                        " values runs past the end of the file (truncated file)");
        if (i == ilist) poly.clear();
        for (long long k = 0; k < static_cast<long long>(n); ++k) {
          double v = body.read(prop.type, "a list value");
          if (i != ilist) continue;
          if (!(std::abs(v) < 1e15))  // also refuses NaN; keeps the cast below defined
            throw IoError(at() + ": " + el.name + " vertex index " + std::to_string(v) +
                          " is out of range");
          poly.push_back(static_cast<long long>(v));
        }
        if (i != ilist) continue;
        if (is_face) {
          if (poly.size() >= 3)
            soup.add_polygon(poly.data(), poly.size(), list_line);
          else
            soup.warnings.push_back(at() + ": face " + std::to_string(face_no) + " with " +
                                    std::to_string(poly.size()) + " vertices ignored");
          ++face_no;
        } else {  // triangle strips, -1 restarts; every other triangle is reversed
          size_t s = 0;
          for (size_t k = 0; k <= poly.size(); ++k) {
            if (k < poly.size() && poly[k] >= 0) continue;
            for (size_t j = s; j + 2 < k; ++j) {
              if ((j - s) % 2 == 0)
                soup.add_triangle(poly[j], poly[j + 1], poly[j + 2], list_line);
              else
                soup.add_triangle(poly[j + 1], poly[j], poly[j + 2], list_line);
            }
            s = k + 1;
          }
        }
      }
      if (is_vertex) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          throw IoError(body.where() + ": vertex " + std::to_string(r) +
                        " has a non-finite coordinate");
        soup.points.push_back(p);
      }
    }
  }
  if (body.remaining() > 0 && *format != Format::Ascii)
    soup.warnings.push_back(source + ": " + std::to_string(body.remaining()) +
                            " bytes after the last PLY element were ignored");
  return soup;
}

}  // namespace geotext
