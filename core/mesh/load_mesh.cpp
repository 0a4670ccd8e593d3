#include "core/mesh/load_mesh.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/base/errors.h"
#include "core/mesh/mesh_from_soup.h"
#include "core/mesh/mesh_readers.h"

namespace geotext {
namespace {

std::string read_whole_file(const std::filesystem::path& path, const std::string& source) {
  std::error_code ec;
  auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw IoError(source + ": no such file");
  if (std::filesystem::is_directory(status))
    throw IoError(source + ": is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(source + ": cannot open for reading (" + std::strerror(errno) + ")");
  std::string bytes;
  in.seekg(0, std::ios::end);
  auto size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0) {
    bytes.resize(static_cast<size_t>(size));
    in.read(bytes.data(), size);
    if (in.gcount() != size) throw IoError(source + ": read error");
  } else {  // a pipe or special file reports no size: read as a stream
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (bytes.empty()) throw IoError(source + ": the file is empty");
  return bytes;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

const std::vector<std::string>& mesh_extensions() {
  static const std::vector<std::string> ext = {".obj", ".ply", ".stl", ".off", ".gltf", ".glb"};
  return ext;
}

LoadedMesh load_mesh(const std::filesystem::path& path) {
  LoadedMesh out;
  out.report = load_mesh(path, out.mesh);
  return out;
}

LoadReport load_mesh(const std::filesystem::path& path, Mesh& out) {
  const std::string source = path.string();
  const std::string ext = lower(path.extension().string());
  const auto& known = mesh_extensions();
  if (std::find(known.begin(), known.end(), ext) == known.end()) {
    // Existence first: a missing file is the more useful message.
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw IoError(source + ": no such file");
    throw IoError(source + ": unknown mesh format '" + ext +
                  "' (expected .obj, .ply, .stl, .off, .gltf or .glb)");
  }
  const std::string bytes = read_whole_file(path, source);
  PolygonSoup soup;
  if (ext == ".obj") soup = read_obj(bytes, source);
  else if (ext == ".ply") soup = read_ply(bytes, source);
  else if (ext == ".stl") soup = read_stl(bytes, source);
  else if (ext == ".off") soup = read_off(bytes, source);
  else soup = read_gltf(path, bytes, ext == ".glb", source);
  return mesh_from_soup(soup, source, out);
}

}  // namespace geotext
