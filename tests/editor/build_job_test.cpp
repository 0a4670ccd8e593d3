// The live pipeline pieces on a generated sphere: the in-frame layout preview and the
// worker build, whose superseded runs are cancelled and never reach the UI.
#include "editor/app/build_job.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <thread>

#include "core/mesh/make_shapes.h"
#include "editor/app/commands.h"
#include "editor/app/live_preview.h"

namespace geotext::editor {
namespace {

std::shared_ptr<const PipelineMesh> sphere() {
  static auto m = make_pipeline_mesh(make_icosphere({.radius = 1.0, .subdivisions = 4}));
  return m;
}

ProjectItem item_on_sphere(double offset) {
  auto pm = sphere();
  ProjectItem it = default_item(pm->geometry.bbox.diagonal());
  it.text = "Hi";
  it.size = 0.3;
  it.offset = offset;
  // Three points along the equator, in front (+z), snapped onto the sphere.
  for (double a : {-0.6, 0.0, 0.6}) {
    SnapResult s = pm->query.closest_point({std::sin(a), 0.0, std::cos(a)});
    it.curve.push_back(curve_point(s.point, s.position));
  }
  return it;
}

ItemPreview preview_of(const ProjectItem& it, FontCache& fonts) {
  return update_item_front(*sphere(), it, fonts, preview_front_options());
}

TEST(ItemPreview, LaysTextOutOnTheCurve) {
  FontCache fonts;
  ItemPreview p = preview_of(item_on_sphere(0.02), fonts);
  EXPECT_TRUE(p->error.empty()) << p->error;
  ASSERT_TRUE(p->curve);
  ASSERT_TRUE(p->text);
  EXPECT_TRUE(p->complete());
  EXPECT_NEAR(p->curve->curve.length, 1.2, 0.05);  // arc of 1.2 rad on the unit sphere
  EXPECT_EQ(p->text->glyphs.size(), 2u);
  for (const auto& g : p->text->glyphs) EXPECT_FALSE(g.contours.empty());
}

TEST(ItemPreview, TooFewPointsIsNotAnError) {
  FontCache fonts;
  ProjectItem it = item_on_sphere(0.0);
  it.curve.resize(1);
  ItemPreview p = preview_of(it, fonts);
  EXPECT_FALSE(p->curve);
  EXPECT_TRUE(p->error.empty());
  EXPECT_FALSE(p->complete());
}

TEST(ItemPreview, BadInputBecomesAMessage) {
  FontCache fonts;
  ProjectItem it = item_on_sphere(0.0);
  it.size = 5.0;  // far longer than the curve
  ItemPreview p = preview_of(it, fonts);
  EXPECT_TRUE(p->curve);
  EXPECT_FALSE(p->text);
  EXPECT_FALSE(p->error.empty());
  EXPECT_TRUE(p->failure);
}

// The worker starts from the preview's front half: given the item's preview it runs no
// Snap, Curve or Layout stage, and builds the same patch as a run from scratch.
TEST(BuildJob, StartsFromThePreviewsFront) {
  FontCache fonts;
  const ProjectItem it = item_on_sphere(0.02);
  BuildJob job;
  std::vector<PipelineStage> stages;  // written by the worker, read after wait()
  BuildRequest req;
  req.mesh = sphere();
  req.items = {it};
  req.fronts = {preview_of(it, fonts)};
  req.options.build_output = false;
  req.options.on_stage = [&](PipelineStage s, size_t) { stages.push_back(s); };
  job.request(req);
  auto from_front = job.wait();
  ASSERT_TRUE(from_front && from_front->ok) << (from_front ? from_front->error : "");
  EXPECT_EQ(stages, (std::vector<PipelineStage>{PipelineStage::Build, PipelineStage::Merge}));

  stages.clear();
  req.fronts.clear();
  job.request(req);
  auto scratch = job.wait();
  ASSERT_TRUE(scratch && scratch->ok);
  EXPECT_EQ(stages.front(), PipelineStage::Snap);
  EXPECT_EQ(from_front->result.patch.faces, scratch->result.patch.faces);
  EXPECT_EQ(from_front->result.patch.vertices, scratch->result.patch.vertices);
  EXPECT_EQ(from_front->result.report.valid_solid, scratch->result.report.valid_solid);
}

TEST(BuildJob, BuildsThePatchOffTheCallingThread) {
  BuildJob job;
  BuildRequest req;
  req.mesh = sphere();
  req.items = {item_on_sphere(0.02)};
  req.options.build_output = false;
  req.options.check_output = false;
  req.revision = 7;
  job.request(req);
  auto out = job.wait();
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->ok) << out->error;
  EXPECT_EQ(out->revision, 7u);
  EXPECT_FALSE(out->result.patch.faces.empty());
  EXPECT_FALSE(out->result.patch.replaced_faces.empty());
  EXPECT_FALSE(job.busy());
}

TEST(BuildJob, OnlyTheNewestRequestIsDelivered) {
  BuildJob job;
  for (uint64_t rev = 1; rev <= 5; ++rev) {
    BuildRequest req;
    req.mesh = sphere();
    req.items = {item_on_sphere(0.01 * static_cast<double>(rev))};
    req.options.build_output = false;
    req.options.check_output = false;
    req.revision = rev;
    job.request(std::move(req));
  }
  auto out = job.wait();
  ASSERT_TRUE(out);
  EXPECT_EQ(out->revision, 5u);
  EXPECT_FALSE(job.take());  // nothing older is left behind
}

TEST(BuildJob, BadInputIsReportedNotThrown) {
  BuildJob job;
  BuildRequest req;
  req.mesh = sphere();
  ProjectItem it = item_on_sphere(0.02);
  it.size = 5.0;
  req.items = {it};
  req.revision = 1;
  job.request(req);
  auto out = job.wait();
  ASSERT_TRUE(out);
  EXPECT_FALSE(out->ok);
  EXPECT_FALSE(out->error.empty());
}

TEST(BuildJob, CancelDropsTheResult) {
  BuildJob job;
  BuildRequest req;
  req.mesh = sphere();
  req.items = {item_on_sphere(0.02)};
  req.revision = 3;
  job.request(req);
  job.cancel();
  job.wait();
  EXPECT_FALSE(job.take());
}

// A run that stops at one checkpoint until the test lets it go, so what a newer request or
// cancel() does to a running build is observed without depending on timing. The gate must
// outlive the job's use of the request.
struct Gate {
  std::promise<void> reached, open;
  std::shared_future<void> go = open.get_future().share();
  // Installs the stop at `stage` of item 0 into `req`.
  void install(BuildRequest& req, PipelineStage stage) {
    req.options.on_stage = [this, stage](PipelineStage s, size_t item) {
      if (s != stage || item != 0) return;
      reached.set_value();
      go.wait();
    };
  }
};

BuildRequest preview_request(uint64_t revision) {
  BuildRequest req;
  req.mesh = sphere();
  req.items = {item_on_sphere(0.005 * static_cast<double>(revision))};
  req.options.build_output = false;
  req.options.check_output = false;
  req.revision = revision;
  return req;
}

TEST(BuildJob, ANewerRequestCancelsTheRunningBuild) {
  BuildJob job;
  Gate gate;
  BuildRequest first = preview_request(1);
  gate.install(first, PipelineStage::Build);
  job.request(first);
  gate.reached.get_future().wait();  // run 1 is inside its build
  job.request(preview_request(2));   // sets run 1's cancel flag
  gate.open.set_value();             // run 1 stops at build_text's first step
  auto out = job.wait();
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->ok) << out->error;
  EXPECT_EQ(out->revision, 2u);
  EXPECT_FALSE(job.take());
  const BuildJobStats st = job.stats();
  EXPECT_EQ(st.requests, 2u);
  EXPECT_EQ(st.started, 2u);
  EXPECT_EQ(st.cancelled, 1u);  // run 1 did not finish in the background
  EXPECT_EQ(st.completed, 1u);
  EXPECT_EQ(st.delivered, 1u);
}

// A slider drag: many requests while a build runs. Only the first and the newest ever run;
// the first is cancelled, the newest is the one outcome.
TEST(BuildJob, ManyRapidRequestsRunOnlyTheNewest) {
  BuildJob job;
  Gate gate;
  BuildRequest first = preview_request(1);
  gate.install(first, PipelineStage::Snap);
  job.request(first);
  gate.reached.get_future().wait();
  const uint64_t n = 30;
  for (uint64_t rev = 2; rev <= n; ++rev) job.request(preview_request(rev));
  gate.open.set_value();
  auto out = job.wait();
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->ok) << out->error;
  EXPECT_EQ(out->revision, n);
  EXPECT_FALSE(job.take());
  const BuildJobStats st = job.stats();
  EXPECT_EQ(st.requests, n);
  EXPECT_LT(st.completed, st.requests);
  EXPECT_EQ(st.started, 2u);
  EXPECT_EQ(st.cancelled, 1u);
  EXPECT_EQ(st.completed, 1u);
}

TEST(BuildJob, CancelStopsTheRunningBuild) {
  BuildJob job;
  Gate gate;
  BuildRequest req = preview_request(4);
  gate.install(req, PipelineStage::Layout);
  job.request(req);
  gate.reached.get_future().wait();
  job.cancel();
  gate.open.set_value();
  EXPECT_FALSE(job.wait());
  EXPECT_FALSE(job.busy());
  const BuildJobStats st = job.stats();
  EXPECT_EQ(st.cancelled, 1u);
  EXPECT_EQ(st.completed, 0u);
  EXPECT_EQ(st.delivered, 0u);
  // The job still works afterwards: the flag is cleared for the next run.
  job.request(preview_request(5));
  auto out = job.wait();
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->ok) << out->error;
  EXPECT_EQ(out->revision, 5u);
}

// Closing the editor mid-build: the destructor cancels the running build and joins its
// worker. The run is held at its Build stage until well after the destructor began (which
// sets the cancel flag at once); let go, it must stop at its next checkpoint, reaching no
// later stage, and the destructor must not return before the run has let go of its stage
// callback (a destructor that detached instead of joining would return while it sleeps).
TEST(BuildJob, DestructorCancelsAndJoinsARunningBuild) {
  std::promise<void> reached, open;
  std::shared_future<void> go = open.get_future().share();
  std::atomic<bool> held{false}, destroyed{false}, returned_late{false};
  std::atomic<int> later_stages{0};
  BuildRequest req = preview_request(6);
  req.options.on_stage = [&](PipelineStage s, size_t item) {
    if (held) {
      ++later_stages;
      return;
    }
    if (s != PipelineStage::Build || item != 0) return;
    held = true;
    reached.set_value();
    go.wait();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (destroyed) returned_late = true;
  };
  auto job = std::make_unique<BuildJob>();
  job->request(req);
  reached.get_future().wait();
  std::thread release([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    open.set_value();
  });
  job.reset();
  destroyed = true;
  release.join();
  EXPECT_FALSE(returned_late) << "the destructor returned while its run was still in a stage callback";
  EXPECT_EQ(later_stages.load(), 0) << "the run went on past the destructor's cancel";
}

}  // namespace
}  // namespace geotext::editor
