// Glyph groups built ahead of the layout's end (see the header).
#include "core/patch/build_groups_ahead.h"

#include <tbb/task_arena.h>

#include "core/patch/glyph_groups.h"

namespace geotext {
namespace {

enum State : int { kQueued, kRunning, kWithdrawn };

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

GroupBuild build_group(const Mesh& mesh, const MeshGeometry& geom,
                       const std::vector<const MappedContour*>& contours, const BuildOptions& group_options,
                       const MappedText* text, bool text_part) {
  GroupBuild b;
  try {
    b.patch = build_text_together(mesh, geom, contours, group_options, &b.report, text,
                                  text_part ? &b.text_part : nullptr);
  } catch (...) {
    b.error = std::current_exception();
  }
  return b;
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
  auto run = [this, build] {
    int queued = kQueued;
    if (!build->state.compare_exchange_strong(queued, kRunning)) return;  // withdrawn
    BuildOptions o = options_;
    o.cancel = &build->stop;
    build->result = build_group(mesh_, geom_, build->contours, o, &build->text, text_part_);
  };
  // Spawned in an isolation region of its own: a thread waiting inside another region (the
  // layout's parallel loops, which run_pipeline isolates) never takes it, so a build cannot
  // stall the layout; an idle core steals it.
  tbb::this_task_arena::isolate([&] { tasks_.run(run); });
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
  }
}

void GroupsAhead::finish() {
  if (builds_.empty()) return;
  drop();
  tasks_.wait();
}

}  // namespace geotext
