// Draws a planned CAPTCHA batch (editor/app/captcha_batch.h) with the editor's renderer
// (scene_renderer.h) into an offscreen framebuffer, 4x multisampled like the editor's
// window, and writes each image as PNG. No outlines, curve or markers: the shaded model
// and the built text only.
#pragma once

#include <filesystem>

#include "core/project/pipeline.h"
#include "editor/app/captcha_batch.h"

namespace geotext::gui {

// Needs a current OpenGL 3.3 context (offscreen_gl.h). Writes dir/<image.file> for every
// image, each atomically; with_text false draws the same views of the plain mesh (the
// reference `--no-text` gives). Throws IoError naming a file that cannot be written.
void write_captcha_images(const PipelineMesh& mesh, const editor::CaptchaBatch& batch,
                          int width, int height, const std::filesystem::path& dir,
                          bool with_text);

}  // namespace geotext::gui
