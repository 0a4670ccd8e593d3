// Keeps the layout preview of every text item up to date with the document, doing only
// the work an edit needs: an unchanged item is skipped; an item whose curve moved re-runs
// the placement curve and the layout but keeps its shaped text; a text or font change
// re-shapes; a layout option (size, spacing, ...) re-runs the layout alone; an offset change
// touches nothing here (it is the build's). This is what the UI thread does per frame while
// a point is dragged, so the editor on a 350k-face mesh keeps up with the mouse: nothing here
// is O(mesh) (docs/BENCHMARKS.md, "Editor: live preview on 350k faces").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/project/pipeline.h"
#include "editor/app/item_preview.h"

namespace geotext::editor {

// How often each stage ran since construction (observable in tests; never reset by clear).
struct LivePreviewCounters {
  uint64_t curves = 0;   // snap + placement curve
  uint64_t shapes = 0;   // font lookup + HarfBuzz shaping
  uint64_t layouts = 0;  // layout_text
};

class LivePreview {
 public:
  // Brings previews() up to date with `items` on `mesh`; returns how many items were
  // recomputed. Call clear() first when the mesh changes.
  size_t update(const PipelineMesh& mesh, const std::vector<ProjectItem>& items);
  void clear();  // forget every preview (a new mesh or document)

  const std::vector<ItemPreview>& previews() const { return previews_; }
  const LivePreviewCounters& counters() const { return counters_; }

 private:
  struct Slot {
    bool valid = false;  // `input` is what previews_[i] was computed from
    ProjectItem input;
    bool shaped = false;  // `run` (or `shape_error`) is the shaping of shaped_font/text
    std::string shaped_font, shaped_text, shape_error;
    GlyphRun run;
  };
  void layout_stage(const PipelineMesh& mesh, const ProjectItem& item, Slot& slot,
                    ItemPreview& p);
  std::vector<ItemPreview> previews_;
  std::vector<Slot> slots_;
  FontCache fonts_;  // the UI thread's own (the build worker has another)
  LivePreviewCounters counters_;
};

}  // namespace geotext::editor

namespace geotext::editor {

// The items the build worker gets: those whose preview laid the text out without an error
// or a missing glyph (the others show their message instead). `index` receives their
// positions in `items`.
std::vector<ProjectItem> buildable_items(const std::vector<ProjectItem>& items,
                                         const std::vector<ItemPreview>& previews,
                                         std::vector<size_t>* index = nullptr);

}  // namespace geotext::editor
