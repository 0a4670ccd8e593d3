// Procedural test shapes. They are the fixtures of every analytic test, so each is
// deterministic, outward-oriented (CCW seen from outside, conventions.h) and, when closed,
// has no duplicate vertices (exact shared positions, one vertex each).
#pragma once

#include <cstdint>

#include "core/mesh/mesh.h"

namespace geotext {

// A flat rectangle in z = 0, centred at the origin, normal +z.
struct PlaneOptions {
  double size_x = 1, size_y = 1;  // extent along x and y
  int res_x = 10, res_y = 10;     // quads per side, each split into 2 triangles
  double jitter = 0;  // interior vertices move in-plane by up to jitter * cell size (< 0.5)
  uint32_t seed = 1;  // seed of the jitter
};
Mesh make_plane(const PlaneOptions& opt);

// A prism (regular n-gon) cylinder around +z with z in [0, height].
struct CylinderOptions {
  double radius = 1, height = 2;  // circumradius of the n-gon, length along z
  int segments = 32, rings = 8;   // polygon sides; bands of quads along z
  bool capped = true;             // closed with caps; open: two boundary loops
  int cap_rings = 1;              // concentric rings per cap; 1 = a fan around a centre vertex
};
Mesh make_cylinder(const CylinderOptions& opt);

// Subdivided icosahedron projected onto the sphere of `radius` about the origin.
struct IcosphereOptions {
  double radius = 1;
  int subdivisions = 3;  // 1-to-4 splits; 20 * 4^subdivisions faces
};
Mesh make_icosphere(const IcosphereOptions& opt);

// Latitude/longitude sphere about the origin; the poles (0, 0, +-radius) are single vertices.
struct UvSphereOptions {
  double radius = 1;
  int segments = 32, rings = 16;  // longitude sectors; latitude bands (>= 2)
};
Mesh make_uv_sphere(const UvSphereOptions& opt);

// Pyramid cone: regular n-gon base in z = 0, apex (0, 0, height) a single vertex.
struct ConeOptions {
  double radius = 1, height = 1;  // base circumradius, apex height
  int segments = 6, rings = 4;    // base polygon sides; bands along the side
  bool capped = true;             // closed with a base cap; open: one boundary loop
  int cap_rings = 1;              // concentric rings in the base cap; 1 = a fan
};
Mesh make_cone(const ConeOptions& opt);

// Ring torus around +z centred at the origin.
struct TorusOptions {
  double major_radius = 1, minor_radius = 0.3;  // centre-line radius; tube radius
  int major_segments = 48, minor_segments = 24;
};
Mesh make_torus(const TorusOptions& opt);

// Axis-aligned box centred at the origin: each face a subdivisions x subdivisions grid of
// split quads, sharp edges, closed.
struct BoxOptions {
  Vec3 size{1, 1, 1};
  int subdivisions = 4;
};
Mesh make_box(const BoxOptions& opt);

// Displaces every vertex along its (area-weighted) normal by amplitude * n(frequency * p),
// with n a smooth gradient noise in [-1, 1]. Units are mesh units; same seed, same result.
struct NoiseOptions {
  double amplitude = 0.01, frequency = 4;
  uint32_t seed = 1;
};
void displace_noise(Mesh& mesh, const NoiseOptions& opt);

// 1-to-4 midpoint split of every face: original vertices keep their indices, then one new
// vertex per edge (in edge order); face f becomes faces 4f..4f+3. Boundaries are kept.
Mesh subdivide_midpoint(const Mesh& mesh);

// Builds a mesh from indexed triangles that are known to be a valid manifold (the shapes
// above); a face OpenMesh refuses is a bug here, so it asserts. For untrusted input use
// load_mesh, which counts and reports such faces instead.
Mesh mesh_from_triangles(const std::vector<Vec3>& points,
                         const std::vector<std::array<int, 3>>& triangles);

}  // namespace geotext
