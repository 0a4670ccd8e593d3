// Opening in the editor: a mesh opens with one new text item, a project with its own items
// and mesh; a background open delivers once and turns bad input into a message; the recent
// list is newest first, without repeats, at most ten, and survives a restart.
#include "editor/app/scene_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/export/save_mesh.h"
#include "core/mesh/make_shapes.h"
#include "tests/support/test_support.h"

namespace geotext::editor {
namespace {
namespace fs = std::filesystem;

fs::path write_box(const fs::path& dir) {
  const fs::path p = dir / "box.ply";
  save_mesh(p, make_box({.size = {1.0, 1.0, 1.0}, .subdivisions = 2}));
  return p;
}

TEST(SceneFiles, AMeshOpensWithOneItemAndAProjectWithItsOwn) {
  const fs::path dir = geotext::test::make_temp_dir("scene_files");
  const fs::path mesh = write_box(dir);
  LoadedScene s = load_scene(mesh, 40);
  ASSERT_TRUE(s.mesh);
  // The renderer's normals come made: a box's 8 corners are 3 classes each, its 12 edges'
  // inner vertices 2.
  ASSERT_TRUE(s.crease);
  EXPECT_EQ(s.crease->class_vertex.size(), s.mesh->geometry.positions.size() + 8 * 2 + 12 * 1);
  EXPECT_EQ(s.mesh->mesh.n_faces(), make_box({.size = {1.0, 1.0, 1.0}, .subdivisions = 2}).n_faces());
  EXPECT_FALSE(s.project_file);
  ASSERT_EQ(s.project.items.size(), 1u);
  EXPECT_TRUE(s.project.items[0].curve.empty());
  EXPECT_EQ(s.project.mesh, fs::absolute(mesh));

  Project p = s.project;
  p.items[0].text = "Saved";
  p.items.push_back(p.items[0]);
  save_project(dir / "p.json", p);
  LoadedScene opened = load_scene(dir / "p.json", 180);
  ASSERT_TRUE(opened.crease);
  EXPECT_EQ(opened.crease->class_vertex.size(), opened.mesh->geometry.positions.size());  // all smooth
  ASSERT_TRUE(opened.project_file);
  EXPECT_EQ(*opened.project_file, fs::absolute(dir / "p.json"));
  ASSERT_EQ(opened.project.items.size(), 2u);
  EXPECT_EQ(opened.project.items[1].text, "Saved");
  EXPECT_EQ(opened.mesh->mesh.n_faces(), s.mesh->mesh.n_faces());
  fs::remove_all(dir);
}

std::optional<LoadedScene> finish(SceneLoader& loader) {
  for (int k = 0; k < 2000; ++k) {
    if (auto s = loader.take()) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return std::nullopt;
}

TEST(SceneFiles, ABackgroundOpenDeliversOnceAndBadInputIsAMessage) {
  const fs::path dir = geotext::test::make_temp_dir("scene_files");
  SceneLoader loader;
  EXPECT_FALSE(loader.loading());
  EXPECT_TRUE(loader.start(write_box(dir), 40));
  EXPECT_FALSE(loader.start(dir / "other.ply", 40));  // one at a time
  auto s = finish(loader);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->error.empty()) << s->error;
  EXPECT_TRUE(s->mesh);
  EXPECT_FALSE(loader.loading());
  EXPECT_FALSE(loader.take());  // delivered once

  std::ofstream(dir / "broken.ply") << "ply\nformat nonsense\n";
  EXPECT_TRUE(loader.start(dir / "broken.ply", 40));
  auto bad = finish(loader);
  ASSERT_TRUE(bad);
  EXPECT_FALSE(bad->mesh);
  EXPECT_NE(bad->error.find("broken.ply"), std::string::npos) << bad->error;
  fs::remove_all(dir);
}

TEST(RecentFiles, NewestFirstNoRepeatsAtMostTenAndKept) {
  const fs::path dir = geotext::test::make_temp_dir("recent");
  RecentFiles recent(dir / "state" / "recent.txt");
  recent.load();  // no file yet
  EXPECT_TRUE(recent.list().empty());
  for (int i = 0; i < 12; ++i) recent.push(dir / ("m" + std::to_string(i) + ".ply"));
  recent.push(dir / "m5.ply");
  ASSERT_EQ(recent.list().size(), 10u);
  EXPECT_EQ(recent.list()[0], fs::absolute(dir / "m5.ply"));
  EXPECT_EQ(recent.list()[1], fs::absolute(dir / "m11.ply"));
  EXPECT_EQ(std::count(recent.list().begin(), recent.list().end(), fs::absolute(dir / "m5.ply")), 1);
  RecentFiles again(dir / "state" / "recent.txt");
  again.load();
  EXPECT_EQ(again.list(), recent.list());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace geotext::editor
