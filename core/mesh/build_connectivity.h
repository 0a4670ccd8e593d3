// A mesh's halfedges from its triangles in bulk. OpenMesh's add_face searches each new
// face's halfedges one by one among the ones already there and re-links boundary gaps as it
// goes: the largest cost of opening a model. A closed or bordered manifold needs none of
// that: each halfedge's opposite is its side's pair (core/mesh/pair_edges.h), and the arrays are
// filled directly (docs/ARCHITECTURE.md, "Loading").
#pragma once

#include <array>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/pair_edges.h"

namespace geotext {

// Fills the edges, halfedges and faces of `mesh` (its vertices added, no edges or faces yet)
// from `triangles`, as adding them in order with add_face would: face i is triangles[i],
// its halfedge the one from its last corner to its first, edges are numbered in order of first use, each edge's first
// halfedge runs the way its first face runs it, boundary halfedges are linked around each
// hole and a boundary vertex's outgoing halfedge is on the boundary. (An interior vertex's
// outgoing halfedge may differ: any of them is valid.) Returns false, and leaves the mesh
// as it was, when add_face would have to refuse a face or re-link a boundary: a directed edge
// used twice, an edge with more than two faces, or a vertex whose faces form more than one
// fan. The caller then adds the faces one by one.
bool build_connectivity(Mesh& mesh, const std::vector<std::array<int, 3>>& triangles);
// The same with the triangles' edge pairs already found (core/mesh/pair_edges.h).
bool build_connectivity(Mesh& mesh, const std::vector<std::array<int, 3>>& triangles,
                        const EdgePairs& pairs);

}  // namespace geotext
