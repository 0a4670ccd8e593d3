// Smoothed offset directions (see the header).
#include "core/patch/offset_directions.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <queue>

#include "core/geodesic/surface_query.h"

namespace geotext {
namespace {

Vec3 centroid(const MeshGeometry& geom, int f) {
  const auto& c = geom.corners[f];
  return (geom.positions[c[0]] + geom.positions[c[1]] + geom.positions[c[2]]) / 3.0;
}

}  // namespace

SmoothedNormals smooth_face_normals(const MeshGeometry& geom, const std::vector<int>& faces,
                                    const SmoothNormalsOptions& options) {
  // Faces within reach, by a Dijkstra over face adjacency from the text's faces. Centroid
  // to centroid overstates the distance by up to an edge at either end: the margin is the
  // text's own longest edge, twice. The mesh's longest edge would be the same bound on an
  // even mesh, but one long face anywhere (a CAD part's big flat) would make every text's
  // reach that long, and the walk cover most of the mesh.
  const double h = std::max(geom.mean_edge_length, 1e-300);
  double longest = 0.0;
  for (int f : faces) longest = std::max({longest, geom.edge_length[f][0], geom.edge_length[f][1], geom.edge_length[f][2]});
  const double reach = 2.0 * options.radius + 2.0 * longest;
  IndexMap local(4 * faces.size());  // base face -> local index
  std::vector<int> face_of;
  std::vector<double> dist;
  std::vector<Vec3> centre;  // per local index: its centroid, computed once
  using Entry = std::pair<double, int>;  // (distance, local index)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  auto add_face = [&](int f, double d, const Vec3& c) {
    const int i = static_cast<int>(face_of.size());
    local.emplace(f, i);
    face_of.push_back(f);
    dist.push_back(d);
    centre.push_back(c);
    queue.push({d, i});
  };
  for (int f : faces) {
    auto [at, fresh] = local.emplace(f, static_cast<int>(face_of.size()));
    if (!fresh) continue;
    face_of.push_back(f);
    dist.push_back(0.0);
    centre.push_back(centroid(geom, f));
    queue.push({0.0, *at});
  }
  while (!queue.empty()) {
    auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i]) continue;
    const Vec3 c = centre[i];
    for (int g : geom.neighbor[face_of[i]]) {
      if (g < 0) continue;
      const int j = local.find(g);
      const Vec3 cg = j >= 0 ? centre[j] : centroid(geom, g);
      const double dg = d + glm::length(cg - c);
      if (!(dg <= reach)) continue;
      if (j < 0) {
        add_face(g, dg, cg);
      } else if (dg < dist[j]) {
        dist[j] = dg;
        queue.push({dg, j});
      }
    }
  }
  const int n = static_cast<int>(face_of.size());

  // Diffusion of the area-weighted normals: a lazy random walk over face adjacency. Each
  // step moves a face's weight across one of its (up to) three edges with probability 3/4,
  // a step of about h / sqrt(3), so after k steps the kernel's variance per axis is about
  // k h^2 / 8; k = 2 (radius / h)^2 gives a standard deviation of radius / 2.
  std::vector<std::array<int, 3>> adj(n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const int g = geom.neighbor[face_of[i]][k];
      adj[i][k] = g >= 0 ? local.find(g) : -1;
    }
  std::vector<Vec3> w(n), next(n);
  for (int i = 0; i < n; ++i) w[i] = geom.face_area[face_of[i]] * geom.frames[face_of[i]].n;
  const double ratio = options.radius / h;
  const int steps = static_cast<int>(
      std::clamp(std::ceil(2.0 * ratio * ratio), 0.0, static_cast<double>(options.max_iterations)));
  for (int s = 0; s < steps; ++s) {
    for (int i = 0; i < n; ++i) {
      Vec3 sum = w[i];
      int count = 1;
      for (int j : adj[i])
        if (j >= 0) sum += w[j], ++count;
      next[i] = sum / static_cast<double>(count);
    }
    std::swap(w, next);
  }
  SmoothedNormals out;
  out.local = std::move(local);
  out.normal = std::move(w);
  out.adjacent = std::move(adj);
  return out;
}

Vec3 smoothed_normal_at(const MeshGeometry& geom, const SmoothedNormals& field, int face,
                        const Vec3& point, double kernel) {
  return smoothed_normals_at(geom, field, {face}, {point}, kernel).front();
}

std::vector<Vec3> smoothed_normals_at(const MeshGeometry& geom, const SmoothedNormals& field,
                                      const std::vector<int>& faces, const std::vector<Vec3>& points,
                                      double kernel) {
  auto unit = [](const Vec3& n) {
    const double len = glm::length(n);
    return len > 0 ? n / len : Vec3(0.0);
  };
  std::vector<Vec3> field_unit(field.normal.size());
  for (size_t i = 0; i < field.normal.size(); ++i) field_unit[i] = unit(field.normal[i]);
  auto local_of = [&](int f) { return field.local.find(f); };
  // A face of the walk: its base index and its index in the field (-1: not reached by it).
  struct Visit {
    int face, local;
  };
  const double k2 = kernel * kernel;
  std::vector<Vec3> out(points.size());
  // Each point's value is its own: the points are taken in pieces on every core (one after
  // another where the other cores are busy), each piece with its own marks of what it saw.
  constexpr size_t kPointsPerPiece = 64;
  const size_t pieces = (points.size() + kPointsPerPiece - 1) / kPointsPerPiece;
  tbb::parallel_for(size_t{0}, pieces, [&](size_t piece) {
    // Faces seen in the current walk: those of the field by a stamp per field index, the few
    // others in a list.
    std::vector<unsigned> stamp(field.normal.size(), 0);
    unsigned walk = 0;
    std::vector<int> seen_outside;
    std::vector<Visit> stack;
    auto first_visit = [&](const Visit& v) {
      if (v.local >= 0) {
        if (stamp[v.local] == walk) return false;
        stamp[v.local] = walk;
        return true;
      }
      if (std::find(seen_outside.begin(), seen_outside.end(), v.face) != seen_outside.end()) return false;
      seen_outside.push_back(v.face);
      return true;
    };
    for (size_t p = piece * kPointsPerPiece; p < std::min(points.size(), (piece + 1) * kPointsPerPiece); ++p) {
      const int face = faces[p];
      const Vec3& point = points[p];
      ++walk;
      seen_outside.clear();
      const Visit start{face, local_of(face)};
      first_visit(start);
      stack.assign(1, start);
      Vec3 sum(0.0);
      while (!stack.empty()) {
        const Visit at = stack.back();
        stack.pop_back();
        const int f = at.face;
        const auto& c = geom.corners[f];
        const Vec3 a = geom.positions[c[0]], b = geom.positions[c[1]], e = geom.positions[c[2]];
        const Vec3 bary = closest_point_on_triangle(point, a, b, e);
        const Vec3 q = bary.x * a + bary.y * b + bary.z * e;
        const double r2 = glm::dot(q - point, q - point);
        if (f != face && r2 >= k2) continue;  // the face holding the point always counts
        const double w = std::max(0.0, 1.0 - r2 / k2);
        const Vec3 n = at.local >= 0 ? field_unit[at.local] : unit(geom.frames[f].n);
        sum += (geom.face_area[f] * w * w) * n;
        for (int k = 0; k < 3; ++k) {
          const int g = geom.neighbor[f][k];
          if (g < 0) continue;
          // A reached face's neighbours are known by index (-1: not reached); the neighbours
          // of a face the diffusion never reached are looked up.
          const int j = at.local >= 0 ? field.adjacent[at.local][k] : local_of(g);
          const Visit next{g, j};
          if (first_visit(next)) stack.push_back(next);
        }
      }
      const double len = glm::length(sum);
      out[p] = len > 0 ? sum / len : (start.local >= 0 ? field_unit[start.local] : unit(geom.frames[face].n));
    }
  });
  return out;
}

}  // namespace geotext
