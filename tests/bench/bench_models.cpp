#include "tests/bench/bench_models.h"

#include <cmath>
#include <filesystem>

#include "core/base/errors.h"
#include "core/geodesic/surface_query.h"
#include "core/mesh/load_mesh.h"
#include "core/mesh/make_shapes.h"
#include "tests/support/test_support.h"

namespace geotext::bench {
namespace {

bool have_shared(const char* file) {
  const auto dir = test::test_meshes_dir();
  return !dir.empty() && std::filesystem::exists(dir / file);
}

Mesh load_file(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path))
    throw IoError("benchmark model " + path.string() + " is missing");
  return load_mesh(path).mesh;
}

BBox bbox_of(const Mesh& mesh) {
  BBox box;
  for (auto v : mesh.vertices()) box.extend(to_glm(mesh.point(v)));
  return box;
}

// The curve: three points on the side of the model facing +z, hit by rays cast along -z
// at x = centre -/+ span * extent.x and at the centre, all at y = centre + dy * extent.y.
// The text size follows from the chord between the end points, so the word fits on the
// curve with room to spare on every model.
Placement place_facing_z(const Mesh& mesh, double span, double dy) {
  const BBox box = bbox_of(mesh);
  const Vec3 c = 0.5 * (box.min + box.max), e = box.extent();
  const SurfaceQuery query(mesh);
  Placement p;
  for (double fx : {-span, 0.0, span}) {
    const Vec3 from{c.x + fx * e.x, c.y + dy * e.y, box.max.z + e.z};
    const auto hit = query.pick(from, Vec3(0, 0, -1));
    if (!hit) throw InputError("benchmark placement: the ray at x fraction " + std::to_string(fx) +
                               " misses the model");
    p.curve.push_back(hit->position);
  }
  const double chord = glm::length(p.curve.back() - p.curve.front());
  p.word_size = chord / 5.0;    // "GeoText" is ~3.9 em wide in Liberation Sans: ~0.8 chord
  p.letter_size = chord / 4.0;  // one letter ~0.17 chord wide: at 0.08 em deep, 'B' stays
                                // clear of the armadillo's concave folds (no warnings)
  char how[160];
  std::snprintf(how, sizeof how,
                "rays along -z at x = centre %+.2f/0/%+.2f x extent, y = centre %+.2f x extent",
                -span, span, dy);
  p.how = how;
  return p;
}

// dst += src moved by `offset` (a separate component: no shared vertices).
void append(Mesh& dst, const Mesh& src, Vec3 offset) {
  std::vector<Mesh::VertexHandle> map(src.n_vertices());
  for (auto v : src.vertices()) map[size_t(v.idx())] = dst.add_vertex(to_om(to_glm(src.point(v)) + offset));
  for (auto f : src.faces()) {
    const auto c = face_corners(src, f);
    dst.add_face(map[size_t(c[0])], map[size_t(c[1])], map[size_t(c[2])]);
  }
}

Mesh noisy_sphere(int subdivisions) {
  Mesh m = make_icosphere({1.0, subdivisions});
  displace_noise(m, {0.02, 3.0, 7});
  return m;
}

// The bundled bunny, split 1-to-4 until it has at least 10k faces: the paper's bunny has
// 16.6k; the bundled one is a reduced copy (3.7k faces, closed), and midpoint splits keep
// its surface exactly, so the text lands on the same geometry with more faces under it.
Mesh bunny(std::string& source) {
  Mesh m = load_file(test::assets_dir() / "bunny.ply");
  source = "assets/bunny.ply";
  int splits = 0;
  for (; m.n_faces() < 10000; ++splits) m = subdivide_midpoint(m);
  if (splits > 0) source += ", 1-to-4 midpoint split " + std::to_string(splits) + "x";
  return m;
}

// Far-component series: bunny + an icosphere of 20 * 4^k faces ten bunny diagonals away.
int far_subdivisions(const std::string& name) {
  static const std::vector<std::pair<std::string, int>> series = {
      {"far_5k", 4}, {"far_20k", 5}, {"far_82k", 6}, {"far_328k", 7}, {"far_1.3m", 8}};
  for (const auto& [n, k] : series)
    if (n == name) return k;
  return -1;
}

}  // namespace

std::vector<ModelSpec> benchmark_models(bool quick) {
  const std::vector<std::string> word = {"GeoText"};
  const std::vector<std::string> table = {"B", "GeoText"};
  std::vector<ModelSpec> out = {
      {"box_3k", ModelRole::Table, table, true},
      {"bunny", ModelRole::Table, {"B", "L", "O", "GeoText"}, true},
  };
  if (!quick) {
    const bool arm = have_shared("armadillo_43k.ply");
    if (have_shared("igea_269k.ply")) out.push_back({"igea_269k", ModelRole::Table, table, true});
    out.push_back({arm ? "armadillo_346k" : "noisy_sphere_328k", ModelRole::Table, table, true, true});
    out.push_back({arm ? "armadillo_1.4m" : "noisy_sphere_1.3m", ModelRole::Table, table, true});
  }
  for (const char* far : {"far_5k", "far_20k", "far_82k", "far_328k", "far_1.3m"}) {
    if (quick && far_subdivisions(far) > 5) break;
    out.push_back({far, ModelRole::Scaling, word, false});
  }
  return out;
}

BenchModel make_bench_model(const std::string& name) {
  BenchModel m;
  m.name = name;
  const auto shared = test::test_meshes_dir();
  if (name == "box_3k") {
    m.mesh = make_box({{2, 2, 2}, 16});
    m.source = "make_box 2x2x2, 16x16 quads per side";
    m.placement = place_facing_z(m.mesh, 0.35, 0.0);
  } else if (name == "bunny") {
    m.mesh = bunny(m.source);
    m.placement = place_facing_z(m.mesh, 0.22, 0.0);
  } else if (name == "igea_269k") {
    m.mesh = load_file(shared / "igea_269k.ply");
    m.source = "../shared/meshes/igea_269k.ply";
    m.placement = place_facing_z(m.mesh, 0.22, 0.25);
  } else if (name == "armadillo_346k" || name == "armadillo_1.4m") {
    m.mesh = subdivide_midpoint(load_file(shared / "armadillo_43k.ply"));
    m.source = "../shared/meshes/armadillo_43k.ply, 1-to-4 midpoint split once";
    if (name == "armadillo_1.4m") {
      m.mesh = subdivide_midpoint(m.mesh);
      m.source += " more (twice)";
    }
    m.placement = place_facing_z(m.mesh, 0.12, 0.05);
  } else if (name == "noisy_sphere_328k" || name == "noisy_sphere_1.3m") {
    m.mesh = noisy_sphere(name == "noisy_sphere_328k" ? 7 : 8);
    m.source = std::string("generated stand-in (no ../shared/meshes): icosphere r=1, ") +
               (name == "noisy_sphere_328k" ? "7" : "8") + " subdivisions, noise 0.02";
    m.fallback = true;
    m.placement = place_facing_z(m.mesh, 0.25, 0.0);
  } else if (const int k = far_subdivisions(name); k > 0) {
    m.mesh = bunny(m.source);
    m.placement = place_facing_z(m.mesh, 0.22, 0.0);  // before the far part is added
    const BBox box = bbox_of(m.mesh);
    const double diag = box.diagonal();
    Mesh sphere = make_icosphere({0.5 * diag, k});
    append(m.mesh, sphere, 0.5 * (box.min + box.max) + Vec3(10 * diag, 0, 0));
    m.source += " + icosphere (" + std::to_string(sphere.n_faces()) +
                " faces) 10 diagonals away along +x";
  } else {
    throw InputError("unknown benchmark model '" + name + "'");
  }
  return m;
}

}  // namespace geotext::bench
