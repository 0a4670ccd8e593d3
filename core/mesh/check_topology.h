// The closed / manifold / oriented check of a mesh (the pipeline reports it for the output
// and the base in `Report::output`, core/project/check_output.h). The triangle-list form
// does not go through OpenMesh's halfedges, so it also sees what a halfedge structure could
// not hold: an edge used by three faces, or twice in the same direction.
#pragma once

#include <array>
#include <vector>

#include "core/mesh/mesh.h"

namespace geotext {

struct TopologyCheck {
  bool closed = false;            // every edge has exactly two faces (and there are faces)
  bool manifold = false;          // no edge with > 2 faces, no vertex with several fans
  bool oriented = false;          // no directed edge used twice: neighbours agree
  int boundary_edges = 0;         // edges with one face
  int non_manifold_edges = 0;     // edges with more than two faces
  int non_manifold_vertices = 0;  // vertices whose faces form more than one fan
  int misoriented_edges = 0;      // edges whose two faces run them the same way
  int components = 0;             // edge-connected pieces
};

// Checks the triangles (corner indices into [0, vertex_count)).
TopologyCheck check_topology(const std::vector<std::array<int, 3>>& triangles, int vertex_count);
// The same figures for an OpenMesh mesh, read off its halfedges in one pass (no sort): it
// cannot hold a fin edge or a flipped neighbour, so those counts are 0 there.
TopologyCheck check_topology(const Mesh& mesh);

}  // namespace geotext
