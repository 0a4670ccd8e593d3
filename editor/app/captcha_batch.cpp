#include "editor/app/captcha_batch.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/base/errors.h"
#include "core/font/shape_text.h"

namespace geotext::editor {
namespace {

nlohmann::json vec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// captcha_000.png ...; wide enough for the batch, so that the names sort in order.
std::string image_file(int index, int count) {
  const size_t digits = std::max<size_t>(3, std::to_string(count - 1).size());
  std::string number = std::to_string(index);
  number.insert(0, digits - std::min(digits, number.size()), '0');
  return "captcha_" + number + ".png";
}

}  // namespace

CaptchaBatch plan_captcha_batch(const PipelineMesh& mesh, const CaptchaOptions& options,
                                FontCache& fonts,
                                const std::function<void(const CaptchaImage&)>& on_image) {
  if (options.count < 1) throw InputError("the count must be at least 1");
  if (options.words.empty()) throw InputError("no words to draw from");
  std::vector<std::string> installed;
  for (const std::string& spec : options.fonts) {
    try {
      fonts.get(spec);
      installed.push_back(spec);
    } catch (const FontError&) {
      // Left out: the batch uses the fonts this machine has.
    }
  }
  if (installed.empty())
    throw FontError("none of the CAPTCHA fonts is installed (Liberation Sans, Liberation "
                    "Serif, DejaVu Sans: the Debian packages fonts-liberation2, fonts-dejavu-core)");
  const size_t distinct_words = std::set<std::string>(options.words.begin(), options.words.end()).size();

  const CaptchaSurface surface = make_captcha_surface(mesh.geometry);
  PipelineOptions run;
  run.build_output = false;  // the renderer draws the base and the patch
  run.check_output = false;
  run.check_base = false;    // the base's own intersections are not the text's
  run.find_max_valid_offset = false;  // a refused build is simply replaced by another draw
  std::map<std::pair<std::string, std::string>, double> widths;  // (font, word) -> em
  std::set<std::string> used;
  CaptchaBatch batch;
  for (int i = 0; i < options.count; ++i) {
    CaptchaRng rng(mix_seed(options.seed, static_cast<uint64_t>(i)));
    std::string word;
    do {
      word = options.words[uniform_index(rng, options.words.size())];
    } while (used.count(word) && used.size() < distinct_words);
    used.insert(word);
    const std::string& font = installed[uniform_index(rng, installed.size())];
    auto width = widths.find({font, word});
    if (width == widths.end()) {
      ShapeOptions shape;
      shape.outlines = false;
      width = widths.emplace(std::pair{font, word}, shape_text(fonts.get(font), word, shape).width).first;
    }

    CaptchaImage image;
    image.file = image_file(i, options.count);
    std::string reason = "no placement was tried";
    bool done = false;
    while (!done && image.draws < options.max_draws && image.builds < options.max_builds) {
      // A model too curved for text of the first sizes gets smaller text: the camera comes
      // closer by as much, so on screen it reads the same.
      CaptchaLimits limits = options.limits;
      const double shrink = std::pow(0.8, image.draws / 40);
      limits.min_size *= shrink;
      limits.max_size *= shrink;
      ++image.draws;
      auto scene = draw_captcha_scene(mesh, surface, rng, word, font, width->second, limits,
                                      options.width, options.height, &reason);
      if (!scene) continue;
      ++image.builds;
      PipelineResult result;
      try {
        result = run_pipeline(mesh, {scene->item}, fonts, run);
      } catch (const FontError&) {
        throw;  // the word, not the place: every other place would fail the same way
      } catch (const InputError& e) {
        reason = e.what();
        continue;
      }
      if (!result.report.valid_solid) {
        reason = result.report.invalid_reason;
        continue;
      }
      fit_captcha_camera(*scene, result.items[0].text, options.width, options.height);
      const CaptchaViewCheck view = check_captcha_view(mesh, *scene, result.items[0].text,
                                                       options.limits, options.width, options.height);
      if (!view.ok) {
        reason = view.reason;
        continue;
      }
      image.scene = std::move(*scene);
      image.patch = std::move(result.patch);
      image.max_view_angle_deg = view.max_view_angle_deg;
      done = true;
    }
    if (!done)
      throw InputError("no usable front-facing region for '" + word + "' (image " +
                       std::to_string(i + 1) + ") on " + mesh.file + " after " +
                       std::to_string(image.draws) + " placements and " +
                       std::to_string(image.builds) + " builds; the last one: " + reason);
    if (on_image) {
      on_image(image);
      image.patch = TextPatch{};
    }
    batch.images.push_back(std::move(image));
  }
  return batch;
}

nlohmann::json captcha_answers_json(const CaptchaBatch& batch, const CaptchaOptions& options,
                                    const std::string& mesh, const std::string& words,
                                    bool text_rendered) {
  const CaptchaLimits& l = options.limits;
  nlohmann::json images = nlohmann::json::object();
  for (const CaptchaImage& img : batch.images) {
    const ProjectItem& item = img.scene.item;
    const Camera& cam = img.scene.camera;
    const CaptchaLook& look = img.scene.look;
    nlohmann::json curve = nlohmann::json::array();
    for (const ProjectCurvePoint& p : item.curve) curve.push_back(vec(p.position));
    images[img.file] = {
        {"text", item.text},
        {"placement",
         {{"curve", curve},
          {"mapping", to_string(item.mapping)},
          {"offset", item.offset},
          {"mode", item.offset > 0 ? "emboss" : "engrave"},
          {"size", item.size},
          {"font", item.font},
          {"align", to_string(item.align)},
          {"normal_mode", to_string(item.normal_mode)}}},
        {"view",
         {{"eye", vec(camera_eye(cam))},
          {"target", vec(cam.target)},
          {"up", {0, 1, 0}},
          {"yaw", cam.yaw},
          {"pitch", cam.pitch},
          {"distance", cam.distance},
          {"fov_y", cam.fov_y},
          {"max_view_angle_deg", img.max_view_angle_deg}}},
        {"light", {{"color", vec(look.light_color)}, {"key_offset", vec(look.key_offset)}}},
        {"material",
         {{"background", vec(look.background)},
          {"base_color", vec(look.base_color)},
          {"text_color", vec(look.text_color)}}},
        {"tries", {{"placements", img.draws}, {"builds", img.builds}}}};
  }
  return {{"geotext_captcha", 1},
          {"mesh", mesh},
          {"seed", options.seed},
          {"count", batch.images.size()},
          {"size", {options.width, options.height}},
          {"words", words},
          {"text_rendered", text_rendered},
          {"limits",
           {{"max_view_angle_deg", l.max_view_angle_deg},
            {"max_tilt_deg", l.max_tilt_deg},
            {"max_pitch_deg", l.max_pitch_deg},
            {"max_roll_deg", l.max_roll_deg},
            {"width", {l.min_width, l.max_width}},
            {"margin", l.margin},
            {"size", {l.min_size, l.max_size}}}},
          {"images", images}};
}

}  // namespace geotext::editor
