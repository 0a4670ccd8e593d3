#include "editor/gui/render_captcha.h"

#include <epoxy/gl.h>

#include <algorithm>

#include "core/base/errors.h"
#include "editor/gui/scene_renderer.h"
#include "editor/gui/write_png.h"

namespace geotext::gui {
namespace {

glm::vec4 rgba(const glm::dvec3& c) { return {glm::vec3(c), 1.0f}; }

}  // namespace

// A multisampled colour + depth target and a single-sampled one it resolves into, whose
// pixels are read back.
class CaptchaFramebuffers {
 public:
  CaptchaFramebuffers(int width, int height) {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    const GLsizei samples = std::clamp(max_samples, 0, 4);
    glGenRenderbuffers(3, buffers_);
    glGenFramebuffers(2, fbos_);
    glBindRenderbuffer(GL_RENDERBUFFER, buffers_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, buffers_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbos_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, buffers_[1]);
    const bool ms_complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindRenderbuffer(GL_RENDERBUFFER, buffers_[2]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbos_[1]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers_[2]);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    GEOTEXT_ASSERT(ms_complete && complete, "offscreen framebuffer incomplete");
  }
  ~CaptchaFramebuffers() {
    glDeleteFramebuffers(2, fbos_);
    glDeleteRenderbuffers(3, buffers_);
  }
  CaptchaFramebuffers(const CaptchaFramebuffers&) = delete;
  CaptchaFramebuffers& operator=(const CaptchaFramebuffers&) = delete;

  void bind_for_drawing() const { glBindFramebuffer(GL_FRAMEBUFFER, fbos_[0]); }
  std::vector<uint8_t> resolve_and_read(int width, int height) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbos_[0]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbos_[1]);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbos_[1]);
    std::vector<uint8_t> px = read_pixels(width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return px;
  }

 private:
  GLuint buffers_[3] = {0, 0, 0};  // multisampled colour, multisampled depth, resolved colour
  GLuint fbos_[2] = {0, 0};        // multisampled, resolved
};

CaptchaRenderer::CaptchaRenderer(const PipelineMesh& mesh, int width, int height)
    : mesh_(mesh), width_(width), height_(height), renderer_(std::make_unique<SceneRenderer>()),
      target_(std::make_unique<CaptchaFramebuffers>(width, height)) {
  renderer_->set_mesh(mesh.geometry, RenderSettings{}.crease_degrees);
}

CaptchaRenderer::~CaptchaRenderer() = default;

void CaptchaRenderer::write(const editor::CaptchaImage& image, const std::filesystem::path& path,
                            bool with_text) {
  const editor::CaptchaLook& look = image.scene.look;
  RenderSettings s;
  s.background = rgba(look.background);
  s.base_color = rgba(look.base_color);
  s.text_color = rgba(look.text_color);
  s.key_offset = glm::vec3(look.key_offset);
  s.light_color = glm::vec3(look.light_color);
  if (with_text)
    renderer_->set_patch(image.patch, mesh_.geometry);
  else
    renderer_->clear_patch();
  target_->bind_for_drawing();
  renderer_->draw(image.scene.camera, width_, height_, s, Overlay{});
  write_png(path, width_, height_, target_->resolve_and_read(width_, height_));
}

}  // namespace geotext::gui
