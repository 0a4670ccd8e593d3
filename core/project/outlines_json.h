// The mapped outlines as JSON (`--outlines OUT.json`; keys in docs/CLI.md "emboss"): per
// glyph its character, origin, frame (T, N, n), start arc length, shift, box corners, and
// each contour's points (xyz, face, barycentrics) with its winding sign.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "core/geodesic/mesh_geometry.h"
#include "core/layout/mapped_text.h"

namespace geotext {

// One item's glyphs.
nlohmann::json outlines_to_json(const MeshGeometry& geom, const MappedText& text);
// Several items: {"items": [{"glyphs": [...], "scale": ..., ...}, ...]}.
nlohmann::json outlines_to_json(const MeshGeometry& geom, const std::vector<const MappedText*>& items);

}  // namespace geotext
