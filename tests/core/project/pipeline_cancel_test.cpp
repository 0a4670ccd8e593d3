// Cooperative cancellation of run_pipeline (PipelineOptions::cancel): the run stops at its
// next checkpoint with Cancelled, which is not an InputError, and returns nothing. What the
// tests observe is which checkpoints were reached (on_stage), never how long anything took.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <future>
#include <optional>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/base/errors.h"
#include "core/mesh/make_shapes.h"
#include "core/project/pipeline.h"

namespace geotext {
namespace {

using Stage = std::pair<PipelineStage, size_t>;

// A closed 4 x 4 x 1 box; its top face is z = 0.5.
std::shared_ptr<const PipelineMesh> box_mesh() {
  static auto mesh = make_pipeline_mesh(make_box({.size = {4, 4, 1}, .subdivisions = 8}), "box");
  return mesh;
}

ProjectItem item_on_top(const std::string& text, double y) {
  ProjectItem item;
  item.text = text;
  item.size = 0.6;
  item.offset = 0.05;
  for (double x : {-1.6, 0.0, 1.6}) {
    ProjectCurvePoint p;
    p.position = {x, y, 0.5};
    item.curve.push_back(p);
  }
  return item;
}

std::vector<ProjectItem> two_items() { return {item_on_top("AB", -1.0), item_on_top("CD", 1.0)}; }

TEST(PipelineCancel, CancelledIsNotAnInputError) {
  static_assert(!std::is_base_of_v<InputError, Cancelled>);
  static_assert(std::is_base_of_v<std::exception, Cancelled>);
  std::atomic<bool> flag{false};
  EXPECT_NO_THROW(throw_if_cancelled(nullptr));
  EXPECT_NO_THROW(throw_if_cancelled(&flag));
  flag = true;
  EXPECT_THROW(throw_if_cancelled(&flag), Cancelled);
}

TEST(PipelineCancel, UncancelledRunPassesEveryCheckpointInOrder) {
  FontCache fonts;
  std::atomic<bool> flag{false};
  std::vector<Stage> stages;
  PipelineOptions opt;
  opt.cancel = &flag;
  opt.on_stage = [&](PipelineStage s, size_t item) { stages.push_back({s, item}); };
  PipelineResult r = run_pipeline(*box_mesh(), two_items(), fonts, opt);
  EXPECT_GT(r.output.n_faces(), 0u);
  const std::vector<Stage> want = {
      {PipelineStage::Snap, 0},         {PipelineStage::Curve, 0},  {PipelineStage::Layout, 0},
      {PipelineStage::Build, 0},        {PipelineStage::Snap, 1},   {PipelineStage::Curve, 1},
      {PipelineStage::Layout, 1},       {PipelineStage::Build, 1},  {PipelineStage::Merge, SIZE_MAX},
      {PipelineStage::Output, SIZE_MAX}, {PipelineStage::Check, SIZE_MAX}};
  EXPECT_EQ(stages, want);
}

TEST(PipelineCancel, FlagSetBeforeTheRunThrowsBeforeAnyStage) {
  FontCache fonts;
  std::atomic<bool> flag{true};
  int reached = 0;
  PipelineOptions opt;
  opt.cancel = &flag;
  opt.on_stage = [&](PipelineStage, size_t) { ++reached; };
  std::optional<PipelineResult> result;
  EXPECT_THROW(result = run_pipeline(*box_mesh(), two_items(), fonts, opt), Cancelled);
  EXPECT_FALSE(result);  // nothing, not a partial result
  EXPECT_EQ(reached, 0);
}

// Set at each checkpoint in turn: the run never reaches another one. Setting it just
// before Build also stops build_text itself (its first step checks the flag), so the
// items' Build stage never returns a patch. (Check is the last checkpoint: a flag set
// during the output check is not looked at again, and a caller such as BuildJob discards
// that result as stale.)
TEST(PipelineCancel, FlagSetAtAnyCheckpointStopsBeforeTheNext) {
  FontCache fonts;
  const std::vector<PipelineStage> all = {PipelineStage::Snap,  PipelineStage::Curve,
                                          PipelineStage::Layout, PipelineStage::Build,
                                          PipelineStage::Merge, PipelineStage::Output};
  for (PipelineStage at : all) {
    SCOPED_TRACE(static_cast<int>(at));
    std::atomic<bool> flag{false};
    std::vector<Stage> stages;
    PipelineOptions opt;
    opt.cancel = &flag;
    opt.on_stage = [&](PipelineStage s, size_t item) {
      stages.push_back({s, item});
      if (s == at) flag = true;
    };
    EXPECT_THROW(run_pipeline(*box_mesh(), two_items(), fonts, opt), Cancelled);
    ASSERT_FALSE(stages.empty());
    EXPECT_EQ(stages.back().first, at);
    EXPECT_EQ(std::count_if(stages.begin(), stages.end(), [&](const Stage& s) { return s.first == at; }), 1);
  }
}

TEST(PipelineCancel, BuildTextStopsBetweenItsSteps) {
  auto pm = box_mesh();
  FontCache fonts;
  PipelineOptions opt;
  opt.build_output = false;
  PipelineResult r = run_pipeline(*pm, {item_on_top("AB", 0.0)}, fonts, opt);
  std::atomic<bool> flag{true};
  BuildOptions bo;
  bo.offset = 0.05;
  bo.cancel = &flag;
  EXPECT_THROW(build_text(pm->mesh, pm->geometry, r.items[0].text, bo), Cancelled);
  flag = false;
  BuildReport rep;
  TextPatch patch = build_text(pm->mesh, pm->geometry, r.items[0].text, bo, &rep);
  EXPECT_EQ(patch.faces.size(), r.items[0].patch.faces.size());
}

// A long run (many glyphs on a fine icosphere) on its own thread, stopped from this one:
// the worker pauses at item 0's Build checkpoint until the flag is set here, so the
// outcome does not depend on timing. It must stop inside that item's build, before item 1.
TEST(PipelineCancel, FlagSetFromAnotherThreadStopsALongRunEarly) {
  static auto sphere = make_pipeline_mesh(make_icosphere({.radius = 1.0, .subdivisions = 6}));
  std::vector<ProjectItem> items;
  for (double z : {-0.3, 0.3}) {
    ProjectItem it;
    it.text = "Cancellation";
    it.size = 0.25;
    it.offset = 0.02;
    for (double a : {-1.2, 0.0, 1.2}) {
      ProjectCurvePoint p;
      p.position = {std::sin(a), z, std::cos(a)};
      it.curve.push_back(p);
    }
    items.push_back(it);
  }
  std::atomic<bool> flag{false};
  std::promise<void> at_build, flag_set;
  std::shared_future<void> go = flag_set.get_future().share();
  std::vector<Stage> stages;  // written by the worker only, read after join
  PipelineOptions opt;
  opt.cancel = &flag;
  opt.on_stage = [&](PipelineStage s, size_t item) {
    stages.push_back({s, item});
    if (s == PipelineStage::Build && item == 0) {
      at_build.set_value();
      go.wait();
    }
  };
  bool cancelled = false, finished = false;
  std::thread worker([&] {
    FontCache fonts;
    try {
      run_pipeline(*sphere, items, fonts, opt);
      finished = true;
    } catch (const Cancelled&) {
      cancelled = true;
    }
  });
  at_build.get_future().wait();
  flag = true;
  flag_set.set_value();
  worker.join();
  EXPECT_TRUE(cancelled);
  EXPECT_FALSE(finished);
  const std::vector<Stage> want = {{PipelineStage::Snap, 0},
                                   {PipelineStage::Curve, 0},
                                   {PipelineStage::Layout, 0},
                                   {PipelineStage::Build, 0}};
  EXPECT_EQ(stages, want);
}

}  // namespace
}  // namespace geotext
