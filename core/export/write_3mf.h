// 3MF (3D Manufacturing Format) for slicers, written with lib3mf: one build item whose object
// is made of mesh parts (components), each part with its own base material (the materials
// extension's colour and name), the model's unit and its metadata (docs/CLI.md, "3MF").
// Slicers keep the parts apart, so a text part can print in a second colour or material.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/base/length_unit.h"
#include "core/mesh/mesh.h"

namespace geotext {

struct ModelPart {
  std::string name = "";                        // shown by the slicer ("base", "text")
  const Mesh* mesh = nullptr;                   // triangles; deleted elements are skipped
  std::array<uint8_t, 3> colour = {200, 200, 200};  // sRGB display colour of its material
  std::string material = "";                    // the material's name
  // Optional, one per face: these faces take `marked_colour` / `marked_material` instead
  // (imprinted text on the base: it has no volume of its own to be a part).
  std::vector<bool> marked_faces = {};
  std::array<uint8_t, 3> marked_colour = {0, 0, 0};
  std::string marked_material = "";
};

struct ModelFile {
  std::vector<ModelPart> parts;  // at least one, each with faces
  LengthUnit unit = LengthUnit::Millimeter;
  std::string object_name = "GeoText";
  // 3MF core metadata (Title, Designer, Description, Copyright, LicenseTerms, Rating,
  // CreationDate, ModificationDate, Application); empty values are left out.
  std::vector<std::pair<std::string, std::string>> metadata;
};

// The whole .3mf package in memory. Throws IoError when a part is empty, has more vertices or
// faces than 3MF indices hold, or lib3mf refuses the model (with lib3mf's message).
std::string three_mf_bytes(const ModelFile& file);

// True for a .3mf path (any case): where a caller writes a ModelFile instead of one mesh.
bool is_3mf_path(const std::filesystem::path& path);

// three_mf_bytes written atomically (save_file_atomic): no partial file on any failure.
void save_3mf(const std::filesystem::path& path, const ModelFile& file);

// What a .3mf holds, read back with lib3mf (tests, `geotext info`).
struct ReadPart {
  std::string name;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};
struct ReadModel {
  std::string unit;  // the 3MF name: "millimeter", ...
  std::vector<ReadPart> parts;  // mesh objects in the order of the file's resources
  int build_items = 0;
  int components = 0;           // components of the build item's object (0: a mesh object)
  std::vector<std::pair<std::string, std::string>> metadata;
  std::vector<std::string> materials;  // base material names, in order
};
// Throws IoError naming `path` when lib3mf cannot read it.
ReadModel read_3mf(const std::filesystem::path& path);

}  // namespace geotext
