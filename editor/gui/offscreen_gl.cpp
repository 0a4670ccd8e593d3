#include "editor/gui/offscreen_gl.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>

#include <cstdio>

#include "core/base/errors.h"

namespace geotext::gui {

GlBackend parse_gl_backend(const std::string& text, const std::string& what) {
  if (text == "auto") return GlBackend::Auto;
  if (text == "egl") return GlBackend::Egl;
  if (text == "glfw") return GlBackend::Glfw;
  throw InputError(what + " must be auto, egl or glfw (got '" + text + "')");
}

struct OffscreenGl::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
  ~Egl() {
    if (display == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    eglTerminate(display);
  }
};

struct OffscreenGl::Glfw {
  bool initialised = false;
  GLFWwindow* window = nullptr;
  ~Glfw() {
    if (window) glfwDestroyWindow(window);
    if (initialised) glfwTerminate();
  }
};

namespace {

std::string egl_error() {
  char text[32];
  std::snprintf(text, sizeof text, "EGL error 0x%04x", static_cast<unsigned>(eglGetError()));
  return text;
}

// Opens a display (Mesa's surfaceless platform, or the default display) and makes a 3.3
// core context current on it. Returns "" on success, else why not.
std::string open_egl(EGLDisplay& display, EGLContext& context, EGLSurface& surface,
                     bool surfaceless) {
  if (surfaceless) {
    if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base") ||
        !epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
      return "no surfaceless platform (EGL_MESA_platform_surfaceless)";
    display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  } else {
    display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  }
  if (display == EGL_NO_DISPLAY) return "no display";
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    display = EGL_NO_DISPLAY;
    return "cannot initialise the display (" + egl_error() + ")";
  }
  if (!eglBindAPI(EGL_OPENGL_API)) return "no desktop OpenGL (" + egl_error() + ")";
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                   EGL_BLUE_SIZE, 8, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &configs) || configs < 1)
    return "no OpenGL configuration";
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) return "no 3.3 core context (" + egl_error() + ")";
  // Rendering goes to framebuffer objects; a pbuffer is made only where a context cannot be
  // current without any surface.
  if (!epoxy_has_egl_extension(display, "EGL_KHR_surfaceless_context")) {
    const EGLint pbuffer[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, pbuffer);
    if (surface == EGL_NO_SURFACE) return "no pbuffer surface (" + egl_error() + ")";
  }
  if (!eglMakeCurrent(display, surface, surface, context))
    return "cannot make the context current (" + egl_error() + ")";
  if (epoxy_gl_version() < 33) return "the context is older than OpenGL 3.3";
  return "";
}

std::string g_glfw_error;
void glfw_error(int, const char* text) { g_glfw_error = text; }

std::string renderer_name() {
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return r ? r : "unknown renderer";
}

}  // namespace

OffscreenGl::OffscreenGl(GlBackend backend) {
  std::string why;
  if (backend != GlBackend::Glfw) {
    if (!epoxy_has_egl()) {
      why = "EGL: no EGL library";
    } else {
      for (bool surfaceless : {true, false}) {
        auto egl = std::make_unique<Egl>();
        const std::string failed =
            open_egl(egl->display, egl->context, egl->surface, surfaceless);
        const char* name = surfaceless ? "EGL surfaceless" : "EGL default display";
        if (failed.empty()) {
          egl_ = std::move(egl);
          description_ = std::string(name) + ": " + renderer_name();
          return;
        }
        why += (why.empty() ? "" : "; ") + std::string(name) + ": " + failed;
      }
    }
  }
  if (backend != GlBackend::Egl) {
    auto glfw = std::make_unique<Glfw>();
    g_glfw_error.clear();
    glfwSetErrorCallback(glfw_error);
    glfw->initialised = glfwInit() == GLFW_TRUE;
    if (glfw->initialised) {
      glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
      glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
      glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
      glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
      glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
      glfw->window = glfwCreateWindow(16, 16, "GeoText", nullptr, nullptr);
    }
    if (glfw->window) {
      glfwMakeContextCurrent(glfw->window);
      glfw_ = std::move(glfw);
      description_ = "GLFW hidden window: " + renderer_name();
      return;
    }
    why += (why.empty() ? "" : "; ") + std::string("GLFW: ") +
           (g_glfw_error.empty() ? "no window" : g_glfw_error);
  }
  throw InputError("no OpenGL 3.3 context: " + why +
                   "; run under xvfb-run or install Mesa's EGL and GL drivers (libegl-mesa0, "
                   "libgl1-mesa-dri)");
}

OffscreenGl::~OffscreenGl() = default;

}  // namespace geotext::gui
