// The exact sphere of radius R about the origin, for tests that compare mesh answers with
// analytic ones: exponential and log maps, great-circle interpolation, and de Casteljau's
// construction with it (the spherical Bezier the geodesic one converges to).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/base/types.h"

namespace geotext::test {

// The end of the great circle from p (on the sphere) along tangent vector v, |v| long.
inline Vec3 sphere_exp(double R, Vec3 p, Vec3 v) {
  const double len = glm::length(v);
  if (!(len > 0)) return p;
  return p * std::cos(len / R) + (v / len) * (R * std::sin(len / R));
}

// The tangent vector at p whose exponential map is q: length = great-circle distance.
inline Vec3 sphere_log(double R, Vec3 p, Vec3 q) {
  const Vec3 a = glm::normalize(p), b = glm::normalize(q);
  const double angle = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
  const Vec3 d = b - a * glm::dot(a, b);
  const double len = glm::length(d);
  return len > 0 ? d / len * (R * angle) : Vec3(0.0);
}

inline Vec3 sphere_slerp(double R, Vec3 p, Vec3 q, double t) { return sphere_exp(R, p, sphere_log(R, p, q) * t); }

// De Casteljau with great-circle interpolation in place of the affine one.
inline Vec3 sphere_bezier(double R, std::vector<Vec3> c, double t) {
  for (size_t level = c.size() - 1; level > 0; --level)
    for (size_t i = 0; i < level; ++i) c[i] = sphere_slerp(R, c[i], c[i + 1], t);
  return c[0];
}

// A point put on the sphere along its ray from the centre.
inline Vec3 onto_sphere(double R, Vec3 p) { return glm::normalize(p) * R; }

}  // namespace geotext::test
