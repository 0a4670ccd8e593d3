// Draws a planned CAPTCHA batch (editor/app/captcha_batch.h) with the editor's renderer
// (scene_renderer.h) into an offscreen framebuffer, 4x multisampled like the editor's
// window, and writes each image as PNG. No outlines, curve or markers: the shaded model
// and the built text only.
#pragma once

#include <filesystem>
#include <memory>

#include "core/project/pipeline.h"
#include "editor/app/captcha_batch.h"

namespace geotext::gui {

class SceneRenderer;
class CaptchaFramebuffers;

// Needs a current OpenGL 3.3 context (offscreen_gl.h) for its whole life.
class CaptchaRenderer {
 public:
  // Uploads the mesh once (O(mesh)).
  CaptchaRenderer(const PipelineMesh& mesh, int width, int height);
  ~CaptchaRenderer();
  CaptchaRenderer(const CaptchaRenderer&) = delete;
  CaptchaRenderer& operator=(const CaptchaRenderer&) = delete;

  // Draws one planned image and writes it to `path` atomically; with_text false draws the
  // same view of the plain mesh (the reference `--no-text` gives). Throws IoError naming
  // the file when it cannot be written.
  void write(const editor::CaptchaImage& image, const std::filesystem::path& path,
             bool with_text);

 private:
  const PipelineMesh& mesh_;
  int width_, height_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<CaptchaFramebuffers> target_;
};

}  // namespace geotext::gui
