// A batch of 3D CAPTCHAs (`geotext captcha`, docs/CLI.md; the GeoText paper's application):
// per image a random word built onto the model by the normal pipeline and a readable view of
// it, all decided here without GL; editor/gui/render_captcha.h draws them. The answers file
// describes every image.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/patch/text_patch.h"
#include "core/project/pipeline.h"
#include "editor/app/captcha_scene.h"

namespace geotext::editor {

struct CaptchaOptions {
  int count = 10;              // images
  uint64_t seed = 1;           // image i draws from mix_seed(seed, i): a batch of N is the
                               // first N images of any larger batch with the same seed
  int width = 400, height = 240;  // pixels
  std::vector<std::string> words;  // drawn from; distinct within a batch while any is unused
  // Drawn from per image; those not installed are left out (none installed: FontError).
  std::vector<std::string> fonts = {"Liberation Sans:bold", "Liberation Serif:bold",
                                    "DejaVu Sans:bold"};
  CaptchaLimits limits;
  int max_draws = 400;   // scene draws per image before the mesh counts as unusable
  int max_builds = 12;   // pipeline runs per image (a build refused or failed: another draw)
};

struct CaptchaImage {
  std::string file;            // "captcha_000.png" (more digits from 1001 images on)
  CaptchaScene scene;          // the word (scene.item.text), its placement, view and look
  TextPatch patch;             // the built text on the base mesh (emptied after on_image)
  double max_view_angle_deg = 0;  // the largest eye-to-normal angle met on the text
  int draws = 0, builds = 0;   // tries it took
};

struct CaptchaBatch {
  std::vector<CaptchaImage> images;
};

// Plans every image: draws scenes (draw_captcha_scene) until one builds into a valid solid
// (run_pipeline) whose view passes check_captcha_view; after every 40 draws that did not,
// the size range shrinks by a fifth. Deterministic for options.seed.
// With `on_image`, each image is handed to it as soon as it is planned (to be drawn) and
// its patch is then released, so a large batch holds one patch at a time.
// Throws InputError for count < 1 or no words, naming the word and the last reason when an
// image finds no usable front-facing region within max_draws / max_builds, and FontError
// when no font is installed or a word has a character the font lacks.
CaptchaBatch plan_captcha_batch(const PipelineMesh& mesh, const CaptchaOptions& options,
                                FontCache& fonts,
                                const std::function<void(const CaptchaImage&)>& on_image = {});

// The answers file (docs/CLI.md, "captcha"): per image file its text, placement, view,
// light and material. `mesh` and `words` name the sources as the user gave them
// (`words`: "built-in" or the file); `text_rendered` is false for `--no-text` images.
nlohmann::json captcha_answers_json(const CaptchaBatch& batch, const CaptchaOptions& options,
                                    const std::string& mesh, const std::string& words,
                                    bool text_rendered);

}  // namespace geotext::editor
