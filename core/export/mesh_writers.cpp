// OBJ, PLY, STL and OFF writers. Text formats print the shortest decimal that reads back as
// the same double, so OBJ, ascii PLY and OFF round-trip exactly; binary PLY stores doubles.
#include <bit>
#include <charconv>
#include <cstring>

#include "core/export/mesh_writers.h"

namespace geotext {
namespace {

template <class T>
void append_le(std::string& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

void append_int(std::string& out, long long v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_vec(std::string& out, const Vec3& p) {
  for (int a = 0; a < 3; ++a) {
    if (a) out += ' ';
    append_number(out, p[a]);
  }
}

Vec3 face_normal(const FlatMesh& m, const std::array<int, 3>& f) {
  Vec3 n = glm::cross(m.points[f[1]] - m.points[f[0]], m.points[f[2]] - m.points[f[0]]);
  double len = glm::length(n);
  return len > 0 ? n / len : Vec3(0);
}

}  // namespace

FlatMesh flatten(const Mesh& mesh) {
  FlatMesh m;
  std::vector<int> index(mesh.n_vertices(), -1);
  m.points.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    index[v.idx()] = static_cast<int>(m.points.size());
    m.points.push_back(to_glm(mesh.point(v)));
  }
  m.faces.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    auto c = face_corners(mesh, f);
    m.faces.push_back({index[c[0]], index[c[1]], index[c[2]]});
  }
  return m;
}

std::vector<Vec3> vertex_normals(const FlatMesh& m) {
  std::vector<Vec3> n(m.points.size(), Vec3(0));
  for (const auto& f : m.faces) {
    Vec3 w = glm::cross(m.points[f[1]] - m.points[f[0]], m.points[f[2]] - m.points[f[0]]);
    for (int i : f) n[i] += w;
  }
  for (Vec3& v : n) {
    double len = glm::length(v);
    v = len > 0 ? v / len : Vec3(0, 0, 1);
  }
  return n;
}

void append_number(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::string obj_bytes(const FlatMesh& m, const std::vector<bool>& text, const std::string& mtl_name) {
  std::string out = "# GeoText\n";
  if (!text.empty()) out += "mtllib " + mtl_name + "\n";
  for (const Vec3& p : m.points) {
    out += "v ";
    append_vec(out, p);
    out += '\n';
  }
  auto faces = [&](bool want_text) {
    for (size_t f = 0; f < m.faces.size(); ++f) {
      if (!text.empty() && text[f] != want_text) continue;
      out += 'f';
      for (int i : m.faces[f]) {
        out += ' ';
        append_int(out, i + 1);
      }
      out += '\n';
    }
  };
  if (text.empty()) {
    faces(false);
  } else {
    out += "g base\nusemtl geotext_base\n";
    faces(false);
    out += "g text\nusemtl geotext_text\n";
    faces(true);
  }
  return out;
}

std::string obj_material_bytes() {
  return "# GeoText materials\n"
         "newmtl geotext_base\nKd 0.8 0.8 0.8\n\n"
         "newmtl geotext_text\nKd 0.9 0.55 0.15\n";
}

std::string ply_bytes(const FlatMesh& m, const std::vector<bool>& text, bool binary) {
  std::string out = "ply\nformat ";
  out += binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n";
  out += "comment GeoText\nelement vertex " + std::to_string(m.points.size()) +
         "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
         std::to_string(m.faces.size()) + "\nproperty list uchar int vertex_indices\n";
  if (!text.empty()) out += "property uchar text\n";
  out += "end_header\n";
  if (binary) {
    out.reserve(out.size() + m.points.size() * 24 + m.faces.size() * 14);
    for (const Vec3& p : m.points)
      for (int a = 0; a < 3; ++a) append_le<double>(out, p[a]);
    for (size_t f = 0; f < m.faces.size(); ++f) {
      append_le<uint8_t>(out, 3);
      for (int i : m.faces[f]) append_le<int32_t>(out, i);
      if (!text.empty()) append_le<uint8_t>(out, text[f] ? 1 : 0);
    }
  } else {
    for (const Vec3& p : m.points) {
      append_vec(out, p);
      out += '\n';
    }
    for (size_t f = 0; f < m.faces.size(); ++f) {
      out += '3';
      for (int i : m.faces[f]) {
        out += ' ';
        append_int(out, i);
      }
      if (!text.empty()) out += text[f] ? " 1" : " 0";
      out += '\n';
    }
  }
  return out;
}

std::string stl_bytes(const FlatMesh& m, bool binary) {
  std::string out;
  if (binary) {
    std::string header = "GeoText binary STL";
    header.resize(80, ' ');
    out = header;
    out.reserve(84 + 50 * m.faces.size());
    append_le<uint32_t>(out, static_cast<uint32_t>(m.faces.size()));
    for (const auto& f : m.faces) {
      Vec3 n = face_normal(m, f);
      for (int a = 0; a < 3; ++a) append_le<float>(out, static_cast<float>(n[a]));
      for (int i : f)
        for (int a = 0; a < 3; ++a) append_le<float>(out, static_cast<float>(m.points[i][a]));
      append_le<uint16_t>(out, 0);
    }
    return out;
  }
  out = "solid geotext\n";
  for (const auto& f : m.faces) {
    out += "facet normal ";
    append_vec(out, face_normal(m, f));
    out += "\n outer loop\n";
    for (int i : f) {
      out += "  vertex ";
      append_vec(out, m.points[i]);
      out += '\n';
    }
    out += " endloop\nendfacet\n";
  }
  out += "endsolid geotext\n";
  return out;
}

std::string off_bytes(const FlatMesh& m) {
  std::string out = "OFF\n" + std::to_string(m.points.size()) + " " +
                    std::to_string(m.faces.size()) + " 0\n";
  for (const Vec3& p : m.points) {
    append_vec(out, p);
    out += '\n';
  }
  for (const auto& f : m.faces) {
    out += '3';
    for (int i : f) {
      out += ' ';
      append_int(out, i);
    }
    out += '\n';
  }
  return out;
}

}  // namespace geotext
