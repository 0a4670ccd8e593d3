// An OpenGL 3.3 core context with no window on screen, for rendering headless
// (`geotext captcha`): Mesa's EGL without a display (surfaceless, else a pbuffer on the
// default display; llvmpipe where there is no GPU), else a hidden GLFW window (an X server,
// e.g. under xvfb-run). Drawing goes into framebuffer objects, never to a window.
#pragma once

#include <memory>
#include <string>

namespace geotext::gui {

enum class GlBackend {
  Auto,  // EGL, else GLFW
  Egl,
  Glfw,
};
// "auto" | "egl" | "glfw"; InputError naming `what` otherwise.
GlBackend parse_gl_backend(const std::string& text, const std::string& what);

class OffscreenGl {
 public:
  // Makes the context current on this thread. Throws InputError "no OpenGL 3.3 context:
  // <why each backend failed>; run under xvfb-run or ..." when none can be made.
  explicit OffscreenGl(GlBackend backend = GlBackend::Auto);
  ~OffscreenGl();
  OffscreenGl(const OffscreenGl&) = delete;
  OffscreenGl& operator=(const OffscreenGl&) = delete;

  const std::string& description() const { return description_; }  // "EGL surfaceless: llvmpipe ..."

 private:
  struct Egl;
  struct Glfw;
  std::unique_ptr<Egl> egl_;
  std::unique_ptr<Glfw> glfw_;
  std::string description_;
};

}  // namespace geotext::gui
