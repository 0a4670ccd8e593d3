// What a 3MF of a built result holds (docs/CLI.md, "3MF"): the base and the text as separate
// parts of one object, so that a slicer can print the text in a second colour or material.
// - Embossed text: the base part is the base mesh without it (the raised letters are not cut
//   into it), the text part the raised volume; together they are the embossed solid.
// - Engraved text: the base part is the engraved mesh, the text part the removed volume,
//   which fills the engraving exactly (an inlay; delete the part in the slicer for a plain
//   engraving).
// - Imprinted text has no volume: it stays in the base part, its faces in the text material.
// - A text-only result is the text part alone.
#pragma once

#include <string>

#include "core/export/write_3mf.h"
#include "core/project/pipeline.h"
#include "core/project/project.h"

namespace geotext {

// The parts of a 3MF. file.parts point into `mesh`'s and `result`'s meshes and into `base`:
// keep those alive, and this in place, while the file is used.
struct ModelParts {
  Mesh base;                     // a base of its own (embossed and sunk items mixed), else empty
  std::vector<bool> base_marked; // per base face: imprinted or sunk text (text material)
  ModelFile file;                // parts, unit, metadata
};

// `result` built with PipelineOptions::text_parts (and its output); `items` as built.
// Throws InputError when an embossed or engraved item has no text part (not built with
// text_parts).
void make_model_parts(const PipelineMesh& mesh, const PipelineResult& result,
                      const std::vector<ProjectItem>& items, LengthUnit unit, ModelParts& out);

}  // namespace geotext
