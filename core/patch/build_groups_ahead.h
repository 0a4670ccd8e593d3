// Glyph groups built while the layout still places the glyphs after them (docs/ARCHITECTURE.md,
// "Glyphs on both cores"). The layout only ever moves the glyph it is placing, so a glyph's
// outlines are final once it is placed; a group of glyphs (core/patch/glyph_groups.h) that
// the glyph placed after it does not touch is then cut, offset and checked on another core
// while the layout goes on. build_text takes such a build only for a group of its own final
// grouping with exactly those glyphs: the build's input is then the same contours with the
// same options, so its result is the one build_text would make, whatever the timing.
#pragma once

#include <tbb/task_group.h>

#include <atomic>
#include <exception>
#include <memory>
#include <unordered_map>
#include <vector>

#include "core/base/union_find.h"
#include "core/patch/build_text.h"

namespace geotext {

// One glyph group's build, as build_text merges it.
struct GroupBuild {
  TextPatch patch, text_part;
  BuildReport report;
  std::exception_ptr error;
  TextDraftPtr draft;  // between draft_group and finish_group
};

// The options a glyph group is built with when the text is built in groups: an invalid group
// sends the whole text to build_text_together, which finds the largest valid offset, and
// the groups themselves take the cores.
BuildOptions group_build_options(const BuildOptions& text_options);

// One glyph group built as build_text builds it (with group_build_options), in the halves
// of build_text_together (draft_text, finish_text), its exception kept in the result: the
// calls behind a group built in build_text and one built ahead, so that a build taken stands
// for the group's own. draft_group leaves the draft in b.draft or the error in b.error;
// finish_group then makes the patch (or keeps the error).
void draft_group(const Mesh& mesh, const MeshGeometry& geom,
                 const std::vector<const MappedContour*>& contours, const BuildOptions& group_options,
                 const MappedText* text, GroupBuild& b);
void finish_group(GroupBuild& b, bool text_part);

class GroupsAhead {
 public:
  // `options` and `text_part` as build_text will be given them: it must be, since a build
  // taken stands for the group's own. Keeps references to `mesh` and `geom`. The builds
  // check their own stop flag, not options.cancel: a cancelled run ends at the pipeline's
  // next checkpoint, and this object's end stops them; a build already taken runs to its end.
  GroupsAhead(const Mesh& mesh, const MeshGeometry& geom, const BuildOptions& options, bool text_part);
  // Stops the builds nobody took and waits for them.
  ~GroupsAhead();
  GroupsAhead(const GroupsAhead&) = delete;
  GroupsAhead& operator=(const GroupsAhead&) = delete;

  // LayoutOptions::on_glyph_placed: glyph `glyph` of `text` and every glyph before it are in
  // their final places. Starts the groups it does not touch; a started group it touches is
  // stopped (it is no group of the final text).
  void placed(const MappedText& text, int glyph);

  // build_text's side, once the layout is done: the build started for exactly these glyphs
  // (ascending), complete after finish(); null when none was (the caller builds the group).
  GroupBuild* claim(const std::vector<int>& glyphs);
  // Drafts, on the calling thread, every claimed build no core has begun: with every draft
  // made before any check, a core that comes free takes a whole check (docs/ARCHITECTURE.md,
  // "Glyphs on both cores").
  void draft_claimed();
  // Finishes the claimed build `b` (a claim's result) on the calling thread if it is drafted
  // and no core has taken its finish; otherwise leaves it to the core that has.
  void finish_claimed(GroupBuild* b);
  // Stops every build not claimed (each at its next checkpoint), without waiting.
  void drop();
  // drop(), then waits for every build.
  void finish();

  int started() const { return static_cast<int>(builds_.size()); }  // builds begun, stopped ones too
  int taken() const { return taken_; }                                // builds claimed

 private:
  struct Build;
  void start(int root, const MappedText& text);
  // The build's halves, each done here unless another core has taken it.
  void draft(Build& b);
  void finish_half(Build& b);

  const Mesh& mesh_;
  const MeshGeometry& geom_;
  BuildOptions options_;
  bool text_part_;
  bool off_ = false;  // a glyph's contours named another glyph: no more builds start
  int taken_ = 0;
  UnionFind glyph_sets_{0};
  std::vector<uint8_t> placed_with_contours_;  // per glyph
  std::vector<int> started_at_root_;           // per glyph: its set's build, -1 none
  std::unordered_map<int, int> glyph_of_face_;  // the first glyph touching each face
  std::vector<int> around_;
  std::vector<std::unique_ptr<Build>> builds_;
  tbb::task_group tasks_;
};

}  // namespace geotext
