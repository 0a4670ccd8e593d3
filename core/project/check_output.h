// The report's check of a built output mesh: its closed / manifold / oriented figures
// (core/mesh/check_topology.h) beside the base mesh's, since only a closed manifold base
// promises a closed manifold output.
#pragma once

#include <optional>

#include "core/mesh/check_topology.h"
#include "core/mesh/mesh.h"
#include "core/patch/text_patch.h"
#include "core/project/report.h"

namespace geotext {

// The output's topology beside the base mesh's (`Report::output`). O(base + output).
OutputCheck check_output(const Mesh& base, const Mesh& output);
// The same with the base's figures known already (BaseCheck::topology). O(output).
OutputCheck check_output(const TopologyCheck& base, const Mesh& output);

// The same figures for base-minus-replaced-plus-patch, from the base's and the patch's alone
// in O(patch) (docs/ARCHITECTURE.md, "Output checks"). Only the edges of replaced and patch
// faces change; when the patch keeps the base's boundary edges it touches and adds none, joins
// the base only along the region's border, takes over each piece of the region along all its
// border with one piece of its own and has no piece holding on to nothing, the output has the
// base's boundary, fans and pieces. Otherwise, and for a text-only patch, it returns nullopt
// and the whole output must be checked.
std::optional<OutputCheck> check_output_local(const Mesh& base, const TopologyCheck& base_topology,
                                              const TextPatch& patch);

}  // namespace geotext
