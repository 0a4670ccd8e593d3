// `geotext emboss` and `geotext build` refuse text whose outlines bound no region of the
// surface (here an H taller than a thin torus's tube is round, carried round it by static
// mapping): exit 1, one message naming the item and the glyph, and no file written.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "core/export/save_mesh.h"
#include "core/mesh/make_shapes.h"
#include "tests/support/test_support.h"

namespace geotext {
namespace {

namespace fs = std::filesystem;
using test::run_geotext;

struct TorusDir {
  fs::path dir = test::make_temp_dir("winding");
  TorusDir() {
    save_mesh(dir / "torus.ply", make_torus({.major_radius = 1.0,
                                             .minor_radius = 0.08,
                                             .major_segments = 96,
                                             .minor_segments = 24}));
  }
  ~TorusDir() { fs::remove_all(dir); }
  std::string q(const std::string& name) const { return "'" + (dir / name).string() + "'"; }
  bool exists(const std::string& name) const { return fs::exists(dir / name); }
};

const char* kCurve = "1.08,0,0;0.76,0.76,0;0,1.08,0";

void expect_refusal(const test::CommandResult& r) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("items[0] (\"H\"): the outline of glyph 'H' does not bound a region of "
                       "the surface after mapping"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("make the text smaller or move the curve to a wider part of the mesh"),
            std::string::npos)
      << r.err;
}

TEST(WindingRefusal, EmbossExitsOneAndWritesNothing) {
  TorusDir d;
  auto r = run_geotext("emboss --mesh " + d.q("torus.ply") + " --text H --size 0.9 --offset 0.01 --curve '" +
                       kCurve + "' --out " + d.q("out.obj") + " --report " + d.q("r.json") +
                       " --outlines " + d.q("o.json") + " --save-project " + d.q("p.json"));
  expect_refusal(r);
  EXPECT_FALSE(d.exists("out.obj"));
  EXPECT_FALSE(d.exists("r.json"));
  EXPECT_FALSE(d.exists("o.json"));
  EXPECT_FALSE(d.exists("p.json"));
  // The same text at a size the tube takes is built.
  auto ok = run_geotext("emboss --mesh " + d.q("torus.ply") + " --text H --size 0.6 --offset 0.01 --curve '" +
                        kCurve + "' --out " + d.q("out.obj"));
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(d.exists("out.obj"));
}

TEST(WindingRefusal, BuildExitsOneAndWritesNothing) {
  TorusDir d;
  nlohmann::json doc = nlohmann::json::parse(R"({"version": 1, "mesh": "torus.ply",
    "items": [{"text": "H", "size": 0.9, "offset": 0.01,
               "curve": [{"position": [1.08, 0, 0]}, {"position": [0.76, 0.76, 0]},
                         {"position": [0, 1.08, 0]}]}]})");
  std::ofstream(d.dir / "p.json") << doc.dump(2);
  auto r = run_geotext("build " + d.q("p.json") + " --out " + d.q("out.glb") + " --report " +
                       d.q("r.json"));
  expect_refusal(r);
  EXPECT_FALSE(d.exists("out.glb"));
  EXPECT_FALSE(d.exists("r.json"));
}

}  // namespace
}  // namespace geotext
