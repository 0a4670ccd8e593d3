// 3MF through Debian's lib3mf (its C interface, NMR_DLLInterfaces.h): the package layout, the
// XML and the zip container are the library's, so what we write is what slicers read.
#include "core/export/write_3mf.h"

#include <Model/COM/NMR_DLLInterfaces.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <limits>
#include <memory>

#include "core/base/errors.h"
#include "core/export/mesh_writers.h"
#include "core/export/save_file_atomic.h"

namespace geotext {
namespace {

using namespace NMR;

// Releases a lib3mf instance at the end of its scope.
struct Handle {
  PLib3MFBase* p = nullptr;
  Handle() = default;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (p) lib3mf_release(p);
  }
};

std::string last_error(PLib3MFBase* instance) {
  DWORD code = 0;
  LPCSTR message = nullptr;
  if (instance && lib3mf_getlasterror(instance, &code, &message) == LIB3MF_OK && message && *message)
    return message;
  return "error " + std::to_string(code);
}

// Throws IoError with `what` and lib3mf's message when `result` is a failure.
void check(LIB3MFRESULT result, PLib3MFBase* instance, const std::string& what) {
  if (result != LIB3MF_OK) throw IoError(what + ": " + last_error(instance));
}

DWORD lib3mf_unit(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::Micrometer: return MODELUNIT_MICROMETER;
    case LengthUnit::Millimeter: return MODELUNIT_MILLIMETER;
    case LengthUnit::Centimeter: return MODELUNIT_CENTIMETER;
    case LengthUnit::Meter: return MODELUNIT_METER;
    case LengthUnit::Inch: return MODELUNIT_INCH;
    case LengthUnit::Foot: return MODELUNIT_FOOT;
  }
  return MODELUNIT_MILLIMETER;
}

// lib3mf's string getters: first the size, then the text.
template <class Get>
std::string read_string(Get get) {
  ULONG needed = 0;
  if (get(nullptr, 0, &needed) != LIB3MF_OK || needed == 0) return "";
  std::string s(needed + 1, '\0');
  if (get(s.data(), static_cast<ULONG>(s.size()), &needed) != LIB3MF_OK) return "";
  s.resize(std::strlen(s.c_str()));
  return s;
}

DWORD add_material(PLib3MFModelBaseMaterial* group, const std::string& name,
                   const std::array<uint8_t, 3>& rgb) {
  DWORD index = 0;
  check(lib3mf_basematerial_addmaterialutf8(group, name.c_str(), rgb[0], rgb[1], rgb[2], &index),
        group, "3MF: cannot add the material '" + name + "'");
  // Opaque: lib3mf's RGB call leaves the alpha at 0, which viewers draw as invisible.
  check(lib3mf_basematerial_setdisplaycolorrgba(group, index, rgb[0], rgb[1], rgb[2], 255), group,
        "3MF: cannot colour the material '" + name + "'");
  return index;
}

}  // namespace

std::string three_mf_bytes(const ModelFile& file) {
  if (file.parts.empty()) throw IoError("3MF: there is no part to write");
  Handle model;
  check(lib3mf_createmodel(&model.p), nullptr, "3MF: lib3mf cannot create a model");
  check(lib3mf_model_setunit(model.p, lib3mf_unit(file.unit)), model.p, "3MF: cannot set the unit");
  for (const auto& [key, value] : file.metadata)
    if (!value.empty())
      check(lib3mf_model_addmetadatautf8(model.p, key.c_str(), value.c_str()), model.p,
            "3MF: cannot add the metadata '" + key + "'");

  Handle materials;
  check(lib3mf_model_addbasematerialgroup(model.p, &materials.p), model.p,
        "3MF: cannot add the materials");
  DWORD group = 0;
  check(lib3mf_basematerial_getresourceid(materials.p, &group), materials.p, "3MF: materials");

  // The parts first: an object is defined before the object that refers to it.
  std::vector<std::unique_ptr<Handle>> meshes;
  for (const ModelPart& part : file.parts) {
    if (!part.mesh || part.mesh->n_faces() == 0)
      throw IoError("3MF: the part '" + part.name + "' has no faces");
    const FlatMesh flat = flatten(*part.mesh);
    if (flat.points.size() > std::numeric_limits<DWORD>::max() / 2 ||
        flat.faces.size() > std::numeric_limits<DWORD>::max() / 2)
      throw IoError("3MF: the part '" + part.name + "' is too large for 3MF indices");
    if (!part.marked_faces.empty() && part.marked_faces.size() != flat.faces.size())
      throw IoError("3MF: the part '" + part.name + "' has " + std::to_string(part.marked_faces.size()) +
                    " face marks for " + std::to_string(flat.faces.size()) + " faces");
    std::vector<MODELMESHVERTEX> vertices(flat.points.size());
    for (size_t i = 0; i < flat.points.size(); ++i)
      for (int k = 0; k < 3; ++k) vertices[i].m_fPosition[k] = static_cast<float>(flat.points[i][k]);
    std::vector<MODELMESHTRIANGLE> triangles(flat.faces.size());
    for (size_t i = 0; i < flat.faces.size(); ++i)
      for (int k = 0; k < 3; ++k) triangles[i].m_nIndices[k] = static_cast<DWORD>(flat.faces[i][k]);

    meshes.push_back(std::make_unique<Handle>());
    Handle& mesh = *meshes.back();
    check(lib3mf_model_addmeshobject(model.p, &mesh.p), model.p, "3MF: cannot add the part '" + part.name + "'");
    check(lib3mf_object_setnameutf8(mesh.p, part.name.c_str()), mesh.p, "3MF: cannot name a part");
    check(lib3mf_meshobject_setgeometry(mesh.p, vertices.data(), static_cast<DWORD>(vertices.size()),
                                        triangles.data(), static_cast<DWORD>(triangles.size())),
          mesh.p, "3MF: cannot store the triangles of '" + part.name + "'");
    const DWORD material = add_material(materials.p, part.material.empty() ? part.name : part.material,
                                        part.colour);
    Handle defaults;
    check(lib3mf_object_createdefaultpropertyhandler(mesh.p, &defaults.p), mesh.p, "3MF: part material");
    check(lib3mf_defaultpropertyhandler_setbasematerial(defaults.p, group, material), defaults.p,
          "3MF: part material");
    if (std::find(part.marked_faces.begin(), part.marked_faces.end(), true) != part.marked_faces.end()) {
      const DWORD marked = add_material(materials.p, part.marked_material, part.marked_colour);
      std::vector<ModelResourceID> groups(triangles.size(), group);
      std::vector<DWORD> indices(triangles.size());
      for (size_t i = 0; i < indices.size(); ++i) indices[i] = part.marked_faces[i] ? marked : material;
      Handle properties;
      check(lib3mf_meshobject_createpropertyhandler(mesh.p, &properties.p), mesh.p, "3MF: face materials");
      check(lib3mf_propertyhandler_setbasematerialarray(properties.p, groups.data(), indices.data()),
            properties.p, "3MF: face materials");
    }
  }
  Handle components;
  check(lib3mf_model_addcomponentsobject(model.p, &components.p), model.p,
        "3MF: cannot add the object");
  check(lib3mf_object_setnameutf8(components.p, file.object_name.c_str()), components.p,
        "3MF: cannot name the object");
  for (size_t i = 0; i < meshes.size(); ++i) {
    Handle component;
    check(lib3mf_componentsobject_addcomponent(components.p, meshes[i]->p, nullptr, &component.p),
          components.p, "3MF: cannot add the part '" + file.parts[i].name + "' to the object");
  }
  Handle item;
  check(lib3mf_model_addbuilditem(model.p, components.p, nullptr, &item.p), model.p,
        "3MF: cannot add the build item");

  Handle writer;
  check(lib3mf_model_querywriter(model.p, "3mf", &writer.p), model.p, "3MF: no 3MF writer");
  ULONG64 size = 0;
  check(lib3mf_writer_getstreamsize(writer.p, &size), writer.p, "3MF: cannot write the package");
  std::string bytes(size, '\0');
  check(lib3mf_writer_writetobuffer(writer.p, reinterpret_cast<BYTE*>(bytes.data()), size), writer.p,
        "3MF: cannot write the package");
  return bytes;
}

bool is_3mf_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".3mf";
}

void save_3mf(const std::filesystem::path& path, const ModelFile& file) {
  std::string bytes;
  try {
    bytes = three_mf_bytes(file);
  } catch (const IoError& e) {
    throw IoError("cannot write " + path.string() + ": " + e.what());
  }
  save_file_atomic(path, bytes);
}

ReadModel read_3mf(const std::filesystem::path& path) {
  const std::string where = "cannot read " + path.string() + " as 3MF";
  Handle model;
  check(lib3mf_createmodel(&model.p), nullptr, where);
  Handle reader;
  check(lib3mf_model_queryreader(model.p, "3mf", &reader.p), model.p, where);
  check(lib3mf_reader_readfromfileutf8(reader.p, path.string().c_str()), reader.p, where);
  ReadModel out;
  DWORD unit = 0;
  check(lib3mf_model_getunit(model.p, &unit), model.p, where);
  for (LengthUnit u : {LengthUnit::Micrometer, LengthUnit::Millimeter, LengthUnit::Centimeter,
                       LengthUnit::Meter, LengthUnit::Inch, LengthUnit::Foot})
    if (lib3mf_unit(u) == unit) out.unit = unit_3mf_name(u);
  DWORD count = 0;
  check(lib3mf_model_getmetadatacount(model.p, &count), model.p, where);
  for (DWORD i = 0; i < count; ++i)
    out.metadata.emplace_back(
        read_string([&](LPSTR b, ULONG n, ULONG* need) { return lib3mf_model_getmetadatakeyutf8(model.p, i, b, n, need); }),
        read_string([&](LPSTR b, ULONG n, ULONG* need) { return lib3mf_model_getmetadatavalueutf8(model.p, i, b, n, need); }));

  Handle meshes;
  check(lib3mf_model_getmeshobjects(model.p, &meshes.p), model.p, where);
  BOOL more = false;
  while (lib3mf_resourceiterator_movenext(meshes.p, &more) == LIB3MF_OK && more) {
    Handle mesh;
    check(lib3mf_resourceiterator_getcurrent(meshes.p, &mesh.p), meshes.p, where);
    ReadPart part;
    part.name = read_string([&](LPSTR b, ULONG n, ULONG* need) { return lib3mf_object_getnameutf8(mesh.p, b, n, need); });
    DWORD nv = 0, nt = 0;
    check(lib3mf_meshobject_getvertexcount(mesh.p, &nv), mesh.p, where);
    check(lib3mf_meshobject_gettrianglecount(mesh.p, &nt), mesh.p, where);
    std::vector<MODELMESHVERTEX> v(nv);
    std::vector<MODELMESHTRIANGLE> t(nt);
    if (nv) check(lib3mf_meshobject_getvertices(mesh.p, v.data(), nv, nullptr), mesh.p, where);
    if (nt) check(lib3mf_meshobject_gettriangleindices(mesh.p, t.data(), nt, nullptr), mesh.p, where);
    for (const auto& x : v) part.vertices.emplace_back(x.m_fPosition[0], x.m_fPosition[1], x.m_fPosition[2]);
    for (const auto& x : t)
      part.triangles.push_back({static_cast<int>(x.m_nIndices[0]), static_cast<int>(x.m_nIndices[1]),
                                static_cast<int>(x.m_nIndices[2])});
    out.parts.push_back(std::move(part));
  }

  Handle groups;
  check(lib3mf_model_getbasematerials(model.p, &groups.p), model.p, where);
  while (lib3mf_resourceiterator_movenext(groups.p, &more) == LIB3MF_OK && more) {
    Handle group;
    check(lib3mf_resourceiterator_getcurrent(groups.p, &group.p), groups.p, where);
    DWORD n = 0;
    check(lib3mf_basematerial_getcount(group.p, &n), group.p, where);
    for (DWORD i = 0; i < n; ++i)
      out.materials.push_back(read_string(
          [&](LPSTR b, ULONG len, ULONG* need) { return lib3mf_basematerial_getnameutf8(group.p, i, b, len, need); }));
  }

  Handle items;
  check(lib3mf_model_getbuilditems(model.p, &items.p), model.p, where);
  while (lib3mf_builditemiterator_movenext(items.p, &more) == LIB3MF_OK && more) {
    ++out.build_items;
    Handle item;
    check(lib3mf_builditemiterator_getcurrent(items.p, &item.p), items.p, where);
    Handle object;
    check(lib3mf_builditem_getobjectresource(item.p, &object.p), item.p, where);
    BOOL is_components = false;
    check(lib3mf_object_iscomponentsobject(object.p, &is_components), object.p, where);
    if (is_components) {
      DWORD n = 0;
      check(lib3mf_componentsobject_getcomponentcount(object.p, &n), object.p, where);
      out.components += static_cast<int>(n);
    }
  }
  return out;
}

}  // namespace geotext
