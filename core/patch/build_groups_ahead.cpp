// Glyph groups built ahead of the layout's end (see the header).
#include "core/patch/build_groups_ahead.h"

#include <tbb/task_arena.h>

#include "core/patch/glyph_groups.h"

namespace geotext {
namespace {

// A build's halves are each taken by one core: its own task, or build_text's thread
// (draft_claimed, finish_claimed), whichever comes first.
enum State : int { kQueued, kDrafting, kDrafted, kFinishing, kDone, kWithdrawn };

}  // namespace

struct GroupsAhead::Build {
  std::vector<int> glyphs;  // ascending
  // The group's glyphs as placed (the others empty): the contours built and the glyph names
  // of its warnings, out of reach of the layout still writing the glyphs after them.
  MappedText text;
  std::vector<const MappedContour*> contours;
  std::atomic<int> state{kQueued};
  std::atomic<bool> stop{false};  // the build's cancellation flag
  bool claimed = false;
  GroupBuild result;
};

BuildOptions group_build_options(const BuildOptions& text_options) {
  BuildOptions o = text_options;
  o.find_max_valid_offset = false;
  o.cut_checks = false;
  return o;
}

void draft_group(const Mesh& mesh, const MeshGeometry& geom,
                 const std::vector<const MappedContour*>& contours, const BuildOptions& group_options,
                 const MappedText* text, GroupBuild& b) {
  try {
    b.draft = draft_text(mesh, geom, contours, group_options, text);
  } catch (...) {
    b.error = std::current_exception();
  }
}

void finish_group(GroupBuild& b, bool text_part) {
  if (b.error) return;
  try {
    b.patch = finish_text(std::move(b.draft), &b.report, text_part ? &b.text_part : nullptr);
  } catch (...) {
    b.error = std::current_exception();
  }
}

GroupsAhead::GroupsAhead(const Mesh& mesh, const MeshGeometry& geom, const BuildOptions& options,
                         bool text_part)
    : mesh_(mesh), geom_(geom), options_(group_build_options(options)), text_part_(text_part) {}

GroupsAhead::~GroupsAhead() {
  try {
    finish();
  } catch (...) {  // the builds catch their own exceptions; nothing is left to report
  }
}

void GroupsAhead::placed(const MappedText& text, int glyph) {
  const int n = static_cast<int>(text.glyphs.size());
  if (glyph_sets_.parent.empty()) {
    glyph_sets_ = UnionFind(n);
    placed_with_contours_.assign(n, 0);
    started_at_root_.assign(n, -1);
  }
  if (off_ || glyph < 0 || glyph >= static_cast<int>(glyph_sets_.parent.size())) return;
  // Joins the sets of a and b; a build started for either is no group of the final text.
  auto join = [&](int a, int b) {
    const int ra = glyph_sets_.find(a), rb = glyph_sets_.find(b);
    if (ra == rb) return;
    for (int r : {ra, rb})
      if (started_at_root_[r] >= 0) {
        builds_[started_at_root_[r]]->stop = true;
        started_at_root_[r] = -1;
      }
    glyph_sets_.unite(ra, rb);
  };
  const MappedGlyph& g = text.glyphs[glyph];
  for (const MappedContour& c : g.contours) {
    if (c.glyph != glyph) {  // not laid out glyph by glyph: nothing more is built ahead
      off_ = true;
      return;
    }
    for_each_touched_face(geom_, c, around_, [&](int face) {
      const auto [at, fresh] = glyph_of_face_.emplace(face, glyph);
      if (!fresh) join(at->second, glyph);
    });
  }
  if (!g.contours.empty()) placed_with_contours_[glyph] = 1;
  const int root_here = glyph_sets_.find(glyph);
  for (int j = 0; j < glyph; ++j)
    if (placed_with_contours_[j] && glyph_sets_.find(j) == j && j != root_here && started_at_root_[j] < 0)
      start(j, text);
}

void GroupsAhead::start(int root, const MappedText& text) {
  auto b = std::make_unique<Build>();
  b->text.scale = text.scale;
  b->text.glyphs.resize(text.glyphs.size());
  for (int j = 0; j < static_cast<int>(placed_with_contours_.size()); ++j)
    if (placed_with_contours_[j] && glyph_sets_.find(j) == root) {
      b->glyphs.push_back(j);
      b->text.glyphs[j] = text.glyphs[j];
    }
  for (int j : b->glyphs)
    for (const MappedContour& c : b->text.glyphs[j].contours) b->contours.push_back(&c);
  started_at_root_[root] = static_cast<int>(builds_.size());
  Build* build = b.get();
  builds_.push_back(std::move(b));
  // Each half the build's own task finds untaken, it does (a withdrawn build has neither).
  auto run = [this, build] {
    draft(*build);
    finish_half(*build);
  };
  // Spawned in an isolation region of its own: a thread waiting inside another region (the
  // layout's parallel loops, which run_pipeline isolates) never takes it, so a build cannot
  // stall the layout; an idle core steals it.
  tbb::this_task_arena::isolate([&] { tasks_.run(run); });
}

void GroupsAhead::draft(Build& b) {
  int queued = kQueued;
  if (!b.state.compare_exchange_strong(queued, kDrafting)) return;
  BuildOptions o = options_;
  o.cancel = &b.stop;
  draft_group(mesh_, geom_, b.contours, o, &b.text, b.result);
  b.state.store(kDrafted);
}

void GroupsAhead::finish_half(Build& b) {
  int drafted = kDrafted;
  if (!b.state.compare_exchange_strong(drafted, kFinishing)) return;
  finish_group(b.result, text_part_);
  b.state.store(kDone);
}

void GroupsAhead::draft_claimed() {
  for (const auto& b : builds_)
    if (b->claimed) draft(*b);
}

void GroupsAhead::finish_claimed(GroupBuild* result) {
  for (const auto& b : builds_)
    if (b->claimed && &b->result == result) finish_half(*b);
}

GroupBuild* GroupsAhead::claim(const std::vector<int>& glyphs) {
  for (const auto& b : builds_) {
    if (b->stop || b->claimed || b->glyphs != glyphs) continue;
    // Taken even when no core has begun it yet: finish() then runs it on the waiting thread,
    // so which groups are taken does not depend on the timing.
    b->claimed = true;
    ++taken_;
    return &b->result;
  }
  return nullptr;
}

void GroupsAhead::drop() {
  for (const auto& b : builds_) {
    if (b->claimed) continue;
    b->stop = true;
    int queued = kQueued;
    b->state.compare_exchange_strong(queued, kWithdrawn);
    int drafted = kDrafted;  // a draft nobody takes is not finished
    b->state.compare_exchange_strong(drafted, kWithdrawn);
  }
}

void GroupsAhead::finish() {
  if (builds_.empty()) return;
  drop();
  tasks_.wait();
  // Every claimed build's task has run: what it found taken, the taker has done, but a
  // claimed build drafted here after its task passed it by is still to finish.
  for (const auto& b : builds_)
    if (b->claimed) {
      draft(*b);
      finish_half(*b);
    }
}

}  // namespace geotext
