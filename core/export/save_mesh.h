// Saving a mesh as OBJ, PLY, STL, OFF, glTF or GLB. The format comes from the extension.
// Every file is written to a temporary beside the target and renamed over it, so a failed
// save leaves no partial file.
#pragma once

#include <filesystem>
#include <vector>

#include "core/mesh/mesh.h"

namespace geotext {

struct SaveOptions {
  // Optional per-face flag (empty, or one entry per face in face order). glTF/GLB write the
  // text faces as a second primitive with its own material; OBJ as a second group with its
  // own `usemtl` (and a .mtl beside it); PLY as a per-face `uchar text` property.
  std::vector<bool> text_faces = {};
  bool binary = true;  // PLY and STL: binary (little endian) or ascii
};

// Writes `mesh` to `path` (.obj .ply .stl .off .gltf .glb, case-insensitive). Throws
// IoError for an unknown extension, a text_faces of the wrong size, or an unwritable path;
// then no file is left behind. OBJ, PLY (double) and OFF keep positions exactly; STL and
// glTF store floats.
void save_mesh(const std::filesystem::path& path, const Mesh& mesh, const SaveOptions& opt = {});

}  // namespace geotext
