// The build on screen and File > Export on the thin plate: one build per document revision
// from the previews, an export asked while that build runs waits for it and writes its
// output, an invalid solid becomes a question that writes only on "Export anyway", and a
// document without text exports the mesh as it is.
#include "editor/app/exporter.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "core/export/write_3mf.h"
#include "core/mesh/check_topology.h"
#include "core/mesh/load_mesh.h"
#include "core/patch/apply_patch.h"
#include "tests/editor/thin_plate.h"
#include "tests/support/test_support.h"

namespace geotext::editor {
namespace {
namespace fs = std::filesystem;

struct Editor {
  std::vector<ProjectItem> items;
  uint64_t revision = 1;
  LivePreview live;
  ShownBuild shown;
  Exporter exporter;
  explicit Editor(std::vector<ProjectItem> it) : items(std::move(it)) {
    live.update(test::thin_plate(), items);
  }
  ShownBuild::Change request() {
    return shown.request(test::thin_plate_ptr(), revision, items, live.previews());
  }
  ExportEvent export_to(const fs::path& path, bool text_only = false,
                        LengthUnit unit = LengthUnit::Millimeter) {
    return exporter.request(path, text_only, test::thin_plate_ptr(), items, live.previews(),
                            shown, revision, unit);
  }
  // Frames until the exporter reports (as the editor polls it, without blocking).
  std::optional<ExportEvent> frames() {
    for (int k = 0; k < 6000; ++k) {
      shown.take(false);
      if (auto e = exporter.update(shown, revision, false)) return e;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return std::nullopt;
  }
};

TEST(ShownBuild, BuildsOncePerRevisionFromThePreviews) {
  Editor ed({test::plate_item(-0.5 * test::kPlateThickness)});
  EXPECT_EQ(ed.request(), ShownBuild::Change::None);
  EXPECT_TRUE(ed.shown.building());
  EXPECT_FALSE(ed.shown.settled(ed.revision));
  EXPECT_EQ(ed.shown.take(true), ShownBuild::Change::Result);
  EXPECT_TRUE(ed.shown.settled(ed.revision));
  EXPECT_FALSE(ed.shown.settled(ed.revision + 1));
  ASSERT_TRUE(ed.shown.have_result());
  EXPECT_TRUE(ed.shown.result().report.valid_solid);
  EXPECT_EQ(ed.shown.result_items(), std::vector<size_t>{0});
  EXPECT_EQ(ed.request(), ShownBuild::Change::None);  // the same revision: nothing asked
  EXPECT_FALSE(ed.shown.building());

  ed.items[0].size = 50.0;  // no longer lays out: nothing to build, the patch goes
  ed.live.update(test::thin_plate(), ed.items);
  ++ed.revision;
  EXPECT_EQ(ed.request(), ShownBuild::Change::Cleared);
  EXPECT_FALSE(ed.shown.have_result());
  EXPECT_TRUE(ed.shown.settled(ed.revision));
}

// The panel's printability check asks for the same revision again, with the findings.
TEST(ShownBuild, PrintChecksRebuildTheRevisionWithTheirFindings) {
  Editor ed({test::plate_item(0.02)});
  ed.request();
  ASSERT_EQ(ed.shown.take(true), ShownBuild::Change::Result);
  EXPECT_TRUE(ed.shown.result().report.items[0].printability.empty());
  // "HI" 0.4 high: its stems are about 0.04 wide, under a 0.1 feature; 0.02 is no 0.05 height.
  ed.shown.set_print_checks(0.1, 0.05, " mm");
  EXPECT_FALSE(ed.shown.settled(ed.revision));
  ed.request();
  ASSERT_EQ(ed.shown.take(true), ShownBuild::Change::Result);
  const auto& found = ed.shown.result().report.items[0].printability;
  int strokes = 0, heights = 0;
  for (const PrintFinding& f : found) strokes += f.kind == "stroke", heights += f.kind == "height";
  EXPECT_EQ(strokes, 2);  // H and I
  EXPECT_EQ(heights, 1);
  ed.shown.set_print_checks(0.1, 0.05, " mm");  // unchanged: nothing asked
  EXPECT_TRUE(ed.shown.settled(ed.revision));
}

TEST(Exporter, AnExportAskedWhileTheBuildRunsWritesThatBuild) {
  fs::path dir = geotext::test::make_temp_dir("exporter");
  Editor ed({test::plate_item(-0.5 * test::kPlateThickness)});
  ed.request();
  const ExportEvent asked = ed.export_to(dir / "out.ply");
  EXPECT_FALSE(asked.error);
  EXPECT_NE(asked.message.find("when the build in progress finishes"), std::string::npos)
      << asked.message;
  EXPECT_FALSE(fs::exists(dir / "out.ply"));
  const ExportEvent second = ed.export_to(dir / "second.ply");  // one export at a time
  EXPECT_TRUE(second.error);
  EXPECT_NE(second.message.find("still running"), std::string::npos) << second.message;
  const auto done = ed.frames();
  ASSERT_TRUE(done);
  EXPECT_FALSE(done->error) << done->message;
  EXPECT_EQ(done->message, "exported " + (dir / "out.ply").string());
  const Mesh expected = apply_patch(test::thin_plate().mesh, ed.shown.result().patch);
  EXPECT_EQ(load_mesh(dir / "out.ply").mesh.n_faces(), expected.n_faces());
  EXPECT_FALSE(ed.exporter.busy());
  fs::remove_all(dir);
}

TEST(Exporter, AnInvalidSolidIsAQuestionAndWritesOnlyOnTheUsersWord) {
  fs::path dir = geotext::test::make_temp_dir("exporter");
  Editor ed({test::plate_item(-3 * test::kPlateThickness)});  // through the plate
  ed.request();
  ed.shown.take(true);
  ASSERT_TRUE(ed.shown.have_result());
  ASSERT_FALSE(ed.shown.result().report.valid_solid);
  EXPECT_EQ(ed.export_to(dir / "bad.glb").message, "exporting " + (dir / "bad.glb").string() + "...");
  ASSERT_TRUE(ed.frames());
  ASSERT_TRUE(ed.exporter.question());
  EXPECT_NE(ed.exporter.question()->invalid_reason.find("not a valid solid"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "bad.glb"));
  EXPECT_NE(ed.exporter.answer(false).message.find("not written"), std::string::npos);
  EXPECT_FALSE(ed.exporter.question());
  EXPECT_FALSE(fs::exists(dir / "bad.glb"));

  ed.export_to(dir / "bad.glb");
  ASSERT_TRUE(ed.frames());
  ASSERT_TRUE(ed.exporter.question());
  EXPECT_TRUE(ed.export_to(dir / "other.glb").error);  // the question first
  const ExportEvent anyway = ed.exporter.answer(true);
  EXPECT_NE(anyway.message.find("(not a valid solid)"), std::string::npos) << anyway.message;
  EXPECT_GT(fs::file_size(dir / "bad.glb"), 0u);
  fs::remove_all(dir);
}

TEST(Exporter, TextOnlyAndNoText) {
  fs::path dir = geotext::test::make_temp_dir("exporter");
  Editor ed({test::plate_item(0.0)});
  ed.export_to(dir / "text.obj", true);
  const auto done = ed.frames();
  ASSERT_TRUE(done);
  EXPECT_FALSE(done->error) << done->message;
  const Mesh text = load_mesh(dir / "text.obj").mesh;
  EXPECT_GT(text.n_faces(), 0u);
  EXPECT_LT(text.n_faces(), test::thin_plate().mesh.n_faces());  // the letters alone

  Editor empty({});
  const ExportEvent base = empty.export_to(dir / "base.off");
  EXPECT_FALSE(base.error) << base.message;
  EXPECT_EQ(load_mesh(dir / "base.off").mesh.n_faces(), test::thin_plate().mesh.n_faces());
  const ExportEvent none = empty.export_to(dir / "none.obj", true);
  EXPECT_TRUE(none.error);
  EXPECT_FALSE(fs::exists(dir / "none.obj"));
  fs::remove_all(dir);
}

// A 3MF is built from the previews with its text part: base and text come back as two
// closed parts in the document's unit; with no text, the base alone.
TEST(Exporter, A3mfHasTheBaseAndTheTextAsParts) {
  fs::path dir = geotext::test::make_temp_dir("exporter");
  Editor ed({test::plate_item(0.02)});
  ed.request();  // the build on screen is not what a 3MF needs: it has no text part
  const ExportEvent started = ed.export_to(dir / "tag.3mf", false, LengthUnit::Centimeter);
  EXPECT_FALSE(started.error) << started.message;
  const auto done = ed.frames();
  ASSERT_TRUE(done);
  EXPECT_FALSE(done->error) << done->message;
  const ReadModel m = read_3mf(dir / "tag.3mf");
  EXPECT_EQ(m.unit, "centimeter");
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.parts[0].name, "base");
  EXPECT_EQ(m.parts[0].triangles.size(), test::thin_plate().mesh.n_faces());  // embossed: untouched
  EXPECT_EQ(m.parts[1].name, "text");
  const TopologyCheck t = check_topology(m.parts[1].triangles, static_cast<int>(m.parts[1].vertices.size()));
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);

  Editor empty({});
  EXPECT_FALSE(empty.export_to(dir / "base.3mf").error);
  const ReadModel base = read_3mf(dir / "base.3mf");
  ASSERT_EQ(base.parts.size(), 1u);
  EXPECT_EQ(base.parts[0].name, "base");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace geotext::editor
