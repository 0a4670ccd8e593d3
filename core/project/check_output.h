// The report's check of a built output mesh: its closed / manifold / oriented figures
// (core/mesh/check_topology.h) beside the base mesh's, since only a closed manifold base
// promises a closed manifold output.
#pragma once

#include "core/mesh/mesh.h"
#include "core/project/report.h"

namespace geotext {

// The output's topology beside the base mesh's (`Report::output`). O(base + output).
OutputCheck check_output(const Mesh& base, const Mesh& output);

}  // namespace geotext
