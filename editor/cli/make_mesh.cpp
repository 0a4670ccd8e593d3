// `geotext make-mesh SHAPE [options] --out OUT`: the procedural test shapes of
// core/mesh/make_shapes.h as files.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "core/base/errors.h"
#include "core/export/save_mesh.h"
#include "core/mesh/make_shapes.h"
#include "core/mesh/mesh_info.h"
#include "editor/cli/verb.h"

namespace geotext::cli {
namespace {

// "A" or "A,B,..." with 1..max_count numbers; a single number fills every slot.
std::vector<double> number_list(const std::string& text, size_t count, const std::string& what) {
  std::vector<double> out;
  size_t start = 0;
  while (true) {
    size_t comma = text.find(',', start);
    out.push_back(parse_number(text.substr(start, comma - start), what));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() == 1) out.assign(count, out[0]);
  if (out.size() != count)
    throw InputError(what + " expects 1 or " + std::to_string(count) + " comma-separated numbers, got '" +
                     text + "'");
  return out;
}

int whole(double v, const std::string& what) {
  if (v != static_cast<double>(static_cast<long long>(v)) || v < -1e9 || v > 1e9)
    throw InputError(what + " expects whole numbers, got " + std::to_string(v));
  return static_cast<int>(v);
}

// Cylinders and cones share their options (both are revolved n-gons with rings and caps).
template <class Options>
Options read_revolved(Args& args, Options o) {
  o.radius = args.number("--radius", o.radius);
  o.height = args.number("--height", o.height);
  o.segments = args.integer("--segments", o.segments);
  o.rings = args.integer("--rings", o.rings);
  o.cap_rings = args.integer("--cap-rings", o.cap_rings);
  o.capped = !args.flag("--open");
  return o;
}

int run_make_mesh(Args& args) {
  // The shape is taken by name wherever it stands, so an option's value is never
  // mistaken for it.
  std::optional<std::string> shape;
  for (const char* name : {"plane", "cylinder", "sphere", "icosphere", "uvsphere", "cone", "torus", "box"})
    if (args.flag(name)) {
      if (shape) throw InputError("give one SHAPE, not both " + *shape + " and " + name);
      shape = name;
    }
  const std::string out = args.required("--out");
  const bool ascii = args.flag("--ascii");
  const int subdivide = args.integer("--subdivide", 0);
  const int noise_seed = args.integer("--noise-seed", 1);
  std::optional<NoiseOptions> noise;
  if (auto v = args.value("--noise")) {
    noise = NoiseOptions{};
    auto comma = v->find(',');
    noise->amplitude = parse_number(v->substr(0, comma), "--noise");
    if (comma != std::string::npos)
      noise->frequency = parse_number(v->substr(comma + 1), "--noise frequency");
    noise->seed = static_cast<uint32_t>(noise_seed);
  }
  if (subdivide < 0 || subdivide > 6)
    throw InputError("--subdivide expects 0..6 (each step makes 4x the faces)");
  if (!shape) {
    if (auto other = args.positional())
      throw InputError("unknown shape '" + *other +
                       "' (plane, cylinder, sphere, uvsphere, cone, torus or box)");
    throw InputError("missing SHAPE (plane, cylinder, sphere, uvsphere, cone, torus or box)");
  }
  const std::string& s = *shape;
  Mesh mesh;
  if (s == "plane") {
    PlaneOptions o;
    if (auto v = args.value("--size")) {
      auto n = number_list(*v, 2, "--size");
      o.size_x = n[0], o.size_y = n[1];
    }
    if (auto v = args.value("--res")) {
      auto n = number_list(*v, 2, "--res");
      o.res_x = whole(n[0], "--res"), o.res_y = whole(n[1], "--res");
    }
    o.jitter = args.number("--jitter", o.jitter);
    o.seed = static_cast<uint32_t>(args.integer("--seed", static_cast<int>(o.seed)));
    mesh = make_plane(o);
  } else if (s == "cylinder") {
    mesh = make_cylinder(read_revolved(args, CylinderOptions{}));
  } else if (s == "sphere" || s == "icosphere") {
    IcosphereOptions o;
    o.radius = args.number("--radius", o.radius);
    o.subdivisions = args.integer("--subdivisions", o.subdivisions);
    mesh = make_icosphere(o);
  } else if (s == "uvsphere") {
    UvSphereOptions o;
    o.radius = args.number("--radius", o.radius);
    o.segments = args.integer("--segments", o.segments);
    o.rings = args.integer("--rings", o.rings);
    mesh = make_uv_sphere(o);
  } else if (s == "cone") {
    mesh = make_cone(read_revolved(args, ConeOptions{}));
  } else if (s == "torus") {
    TorusOptions o;
    o.major_radius = args.number("--major", o.major_radius);
    o.minor_radius = args.number("--minor", o.minor_radius);
    o.major_segments = args.integer("--major-segments", o.major_segments);
    o.minor_segments = args.integer("--minor-segments", o.minor_segments);
    mesh = make_torus(o);
  } else if (s == "box") {
    BoxOptions o;
    if (auto v = args.value("--size")) {
      auto n = number_list(*v, 3, "--size");
      o.size = Vec3(n[0], n[1], n[2]);
    }
    o.subdivisions = args.integer("--subdivisions", o.subdivisions);
    mesh = make_box(o);
  } else {
    GEOTEXT_ASSERT(false, "shape list and dispatch disagree on '" + s + "'");
  }
  args.finish();
  for (int k = 0; k < subdivide; ++k) mesh = subdivide_midpoint(mesh);
  if (noise) displace_noise(mesh, *noise);
  SaveOptions save;
  save.binary = !ascii;
  save_mesh(out, mesh, save);
  const MeshInfo info = compute_mesh_info(mesh);
  std::printf("wrote %s: %s, %d vertices, %d faces, %s\n", out.c_str(), s.c_str(), info.vertices,
              info.faces, info.closed ? "closed" : "open");
  return 0;
}

}  // namespace

GEOTEXT_VERB("make-mesh", "write a procedural test shape (plane, cylinder, sphere, cone, torus, box)",
             "usage: geotext make-mesh SHAPE [shape options] [--subdivide N] [--noise AMP[,FREQ]]\n"
             "                         [--noise-seed S] [--ascii] --out OUT\n"
             "\n"
             "Writes one of the procedural shapes the tests use. All are outward-oriented\n"
             "(CCW seen from outside) and deterministic; closed shapes share every vertex.\n"
             "OUT's extension picks the format: .obj .ply .stl .off .gltf .glb.\n"
             "\n"
             "shapes and their options (defaults in brackets):\n"
             "  plane      flat grid in z = 0, centred, normal +z\n"
             "             --size X[,Y] [1]  --res N[,M] quads per side [10]\n"
             "             --jitter J: move interior vertices in-plane by up to J cells [0, < 0.5]\n"
             "             --seed S: seed of the jitter [1]\n"
             "  cylinder   prism (n-gon) around +z, z in [0, height]\n"
             "             --radius R [1]  --height H [2]  --segments N [32]  --rings N bands [8]\n"
             "             --cap-rings N concentric rings per cap, 1 = fan [1]\n"
             "             --open: no caps (two boundary loops)\n"
             "  sphere     icosphere (alias: icosphere)  --radius R [1]  --subdivisions N [3]\n"
             "  uvsphere   latitude/longitude sphere  --radius R [1]  --segments N [32]  --rings N [16]\n"
             "  cone       pyramid cone, base n-gon in z = 0, apex (0, 0, height)\n"
             "             --radius R [1]  --height H [1]  --segments N [6]  --rings N [4]\n"
             "             --cap-rings N [1]  --open: no base (one boundary loop)\n"
             "  torus      around +z  --major R [1]  --minor r [0.3]\n"
             "             --major-segments N [48]  --minor-segments N [24]\n"
             "  box        centred, sharp edges, each side a grid\n"
             "             --size X[,Y,Z] [1]  --subdivisions N per side [4]\n"
             "\n"
             "for every shape:\n"
             "  --subdivide N       split every triangle into 4, N times (0..6) [0]\n"
             "  --noise AMP[,FREQ]  displace vertices along their normals by smooth noise of\n"
             "                      amplitude AMP (mesh units) and frequency FREQ per unit [4]\n"
             "  --noise-seed S      seed of the noise [1]\n"
             "  --ascii             ascii instead of binary PLY/STL\n"
             "  --out OUT           the file to write (required)\n"
             "\n"
             "example: geotext make-mesh cylinder --segments 64 --open --out tube.obj",
             &run_make_mesh);

}  // namespace geotext::cli
