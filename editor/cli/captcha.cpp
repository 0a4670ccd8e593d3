// `geotext captcha` (docs/CLI.md "captcha"): a batch of 3D CAPTCHA images, the GeoText
// paper's application. editor/app/captcha_batch.h decides every image without GL;
// editor/gui/render_captcha.h draws them in an offscreen context (editor/gui/offscreen_gl.h).
#include <cstdio>
#include <filesystem>
#include <limits>
#include <tuple>

#include "core/base/errors.h"
#include "core/export/save_file_atomic.h"
#include "core/project/pipeline.h"
#include "editor/app/captcha_batch.h"
#include "editor/app/captcha_words.h"
#include "editor/cli/verb.h"
#if GEOTEXT_WITH_EDITOR
#include "editor/gui/offscreen_gl.h"
#include "editor/gui/render_captcha.h"
#endif

namespace geotext::cli {
namespace {
namespace fs = std::filesystem;

const char* kHelp = R"(geotext captcha --mesh M --out DIR [options]

Writes a batch of 3D CAPTCHA images: each a random word embossed or engraved onto a
smooth, front-facing region of the mesh (static or dynamic mapping, chosen at random) by
the same pipeline as `emboss`, seen from a random view that keeps it readable (the eye
within 45 degrees of the surface normal along the whole text, the text left to right and
upright on screen, fully in frame, not hidden), under random light and colours. Writes
DIR/captcha_000.png, ... and, last, DIR/answers.json (each file's text, placement, view,
light and material; see docs/CLI.md).

  --mesh M         the mesh (OBJ, PLY, STL, OFF, glTF, GLB); +Y is up
  --out DIR        the folder for the images and answers.json (made if missing)
  --count N        images (default 10)
  --seed S         0 .. 2^64-1 (default 1): the same seed gives the same words,
                   placements, views and the identical answers.json; the first N images
                   of a larger batch are the batch of N
  --size WxH       image size in pixels, 64..4096 each (default 400x240)
  --words FILE     words to draw from, one a line (default: a few hundred built-in
                   plain English words)
  --no-text        draw the same views of the mesh without the text (a reference for
                   checking that each image shows its word)
  --gl auto|egl|glfw  how to get an OpenGL 3.3 context: Mesa's EGL without a display,
                   else a hidden GLFW window (needs an X server, e.g. xvfb-run); default auto

Needs an editor build (GEOTEXT_BUILD_EDITOR=ON). Nothing is written when no context can
be made or when the mesh offers no usable region for a word.
Exit code 0 on success, 1 on bad input with one message on stderr.)";

#if GEOTEXT_WITH_EDITOR
uint64_t parse_seed(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  if (digits) {
    try {
      size_t used = 0;
      const unsigned long long v = std::stoull(text, &used);
      if (used == text.size()) return v;
    } catch (const std::out_of_range&) {
    }
  }
  throw InputError("--seed must be a whole number from 0 to 18446744073709551615 (got '" +
                   text + "')");
}

int run_captcha(Args& args) {
  const std::string mesh_path = args.required("--mesh");
  const fs::path out = args.required("--out");
  editor::CaptchaOptions opt;
  opt.count = args.integer("--count", 10);
  if (opt.count < 1 || opt.count > 100000)
    throw InputError("--count must be from 1 to 100000");
  if (auto s = args.value("--seed")) opt.seed = parse_seed(*s);
  if (auto s = args.value("--size"))
    std::tie(opt.width, opt.height) = parse_image_size(*s, "--size", 64, 4096, "400x240");
  const std::optional<std::string> words_file = args.value("--words");
  const bool no_text = args.flag("--no-text");
  const std::string gl = args.value("--gl").value_or("auto");
  args.finish();
  const gui::GlBackend backend = gui::parse_gl_backend(gl, "--gl");
  opt.words = words_file ? editor::load_captcha_words(*words_file) : editor::builtin_captcha_words();
  // The context first: without one nothing is computed, and nothing is written.
  gui::OffscreenGl context(backend);
  auto mesh = load_pipeline_mesh(mesh_path, /*start_base_check=*/false);
  FontCache fonts;
  std::error_code ec;
  const bool made_folder = !fs::exists(out, ec) && fs::create_directories(out, ec);
  if (ec) throw IoError("cannot make the folder " + out.string() + ": " + ec.message());
  // Each image is drawn as soon as it is planned; when a later one fails, the ones this run
  // wrote are taken back, so an error leaves no half batch.
  std::vector<fs::path> written;
  editor::CaptchaBatch batch;
  try {
    gui::CaptchaRenderer renderer(*mesh, opt.width, opt.height);
    batch = editor::plan_captcha_batch(*mesh, opt, fonts, [&](const editor::CaptchaImage& image) {
      renderer.write(image, out / image.file, !no_text);
      written.push_back(out / image.file);
    });
    const nlohmann::json answers = editor::captcha_answers_json(
        batch, opt, mesh_path, words_file.value_or("built-in"), !no_text);
    save_file_atomic(out / "answers.json", answers.dump(2) + "\n");
  } catch (...) {
    for (const fs::path& p : written) fs::remove(p, ec);
    if (made_folder) fs::remove(out, ec);  // only when empty
    throw;
  }
  std::printf("%zu images and answers.json in %s (seed %llu, %s)\n", batch.images.size(),
              out.string().c_str(), static_cast<unsigned long long>(opt.seed),
              context.description().c_str());
  return 0;
}
#else
int run_captcha(Args&) {
  throw InputError("this verb needs the editor build: its images are drawn by the editor's "
                   "renderer, and this geotext was built without the editor "
                   "(GEOTEXT_BUILD_EDITOR=OFF); rebuild with -DGEOTEXT_BUILD_EDITOR=ON");
}
#endif

}  // namespace

GEOTEXT_VERB("captcha", "a batch of 3D CAPTCHA images of random words on a mesh, with answers",
             kHelp, &run_captcha);

}  // namespace geotext::cli
