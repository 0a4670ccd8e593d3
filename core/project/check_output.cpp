#include "core/project/check_output.h"

#include "core/mesh/check_topology.h"

namespace geotext {

OutputCheck check_output(const Mesh& base, const Mesh& output) {
  TopologyCheck in = check_topology(base), out = check_topology(output);
  OutputCheck r;
  r.checked = true;
  r.closed = out.closed;
  r.manifold = out.manifold;
  r.oriented = out.oriented;
  r.boundary_edges = out.boundary_edges;
  r.non_manifold_vertices = out.non_manifold_vertices;
  r.non_manifold_edges = out.non_manifold_edges;
  r.components = out.components;
  r.input_closed = in.closed;
  r.input_manifold = in.manifold;
  return r;
}

}  // namespace geotext
