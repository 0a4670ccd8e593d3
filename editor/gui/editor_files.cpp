// Open / save / export / screenshots / recent files of the editor.
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>

#include <fstream>
#include <system_error>

#include "core/base/errors.h"
#include "core/export/save_file_atomic.h"
#include "editor/app/commands.h"
#include "editor/gui/editor_app.h"
#include "editor/gui/write_png.h"

namespace geotext::gui {
namespace fs = std::filesystem;


void EditorApp::message(const std::string& text, bool error) {
  status_ = text;
  status_error_ = error;
  if (!interactive_ && error) throw InputError(text);
}

void EditorApp::request_open(const fs::path& path) {
  if (mesh_ && doc_.dirty()) {
    ask_open_ = path;
  } else {
    open_async(path);
  }
}

void EditorApp::save_to(const fs::path& path) {
  try {
    save_project(path, doc_.project());
    doc_.mark_saved(fs::absolute(path));
    recent_.push(path);
    message("saved " + path.string());
  } catch (const InputError& e) {
    message(e.what(), true);
  }
}

// Nothing of the pipeline runs here: the exporter's worker makes the output
// (editor/app/exporter.h) and take_export() reports what it wrote or asks.
void EditorApp::export_to(const fs::path& path, bool text_only) {
  const editor::ExportEvent e = exporter_.request(path, text_only, mesh_, doc_.project().items,
                                                  previews_, shown_, doc_.revision(),
                                                  doc_.project().unit);
  message(e.message, e.error);
}

void EditorApp::take_export() {
  if (auto e = exporter_.update(shown_, doc_.revision(), !interactive_)) message(e->message, e->error);
}

void EditorApp::write_scene_png(const fs::path& out, int width, int height) {
  // Offscreen: a multisampled framebuffer resolved into a plain one, then read back.
  GLuint fbo[2], rb[3];
  glGenFramebuffers(2, fbo);
  glGenRenderbuffers(3, rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[2]);
  bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  complete = complete && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  std::vector<uint8_t> px;
  if (complete) {
    renderer_->draw(camera_, width, height, render_, overlay_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[1]);
    px = read_pixels(width, height);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(2, fbo);
  glDeleteRenderbuffers(3, rb);
  if (!complete)
    throw InputError("cannot render a " + std::to_string(width) + "x" + std::to_string(height) +
                     " screenshot: the OpenGL driver refused the offscreen framebuffer");
  write_png(out, width, height, px);
}

void EditorApp::screenshot_ui() {
  ui_screenshot_ = false;
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  fs::path out;
  do {
    out = "geotext-screenshot-" + std::to_string(++ui_screenshot_count_) + ".png";
  } while (fs::exists(out));
  try {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    write_png(out, w, h, read_pixels(w, h));
    message("screenshot " + fs::absolute(out).string());
  } catch (const InputError& e) {
    message(e.what(), true);
  }
}

void EditorApp::handle_browser_result(const fs::path& p) {
  if (!p.parent_path().empty()) last_folder_ = p.parent_path();
  BrowserPurpose purpose = browser_purpose_;
  browser_purpose_ = BrowserPurpose::None;
  fs::path path = p;
  auto with_ext = [&](const char* ext) {
    if (!path.has_extension()) path += ext;
  };
  switch (purpose) {
    case BrowserPurpose::Open: request_open(path); break;
    case BrowserPurpose::SaveAs:
      with_ext(".json");
      save_to(path);
      if (quit_after_save_ && !doc_.dirty()) quit_now_ = true;
      quit_after_save_ = false;
      if (open_after_save_ && !doc_.dirty()) open_async(*open_after_save_);
      open_after_save_.reset();
      break;
    case BrowserPurpose::Export: with_ext(".glb"); export_to(path, false); break;
    case BrowserPurpose::ExportTextOnly: with_ext(".glb"); export_to(path, true); break;
    case BrowserPurpose::Screenshot: {
      with_ext(".png");
      int w = 0, h = 0;
      glfwGetFramebufferSize(window_, &w, &h);
      try {
        write_scene_png(path, w, h);
        message("screenshot " + path.string());
      } catch (const InputError& e) {
        message(e.what(), true);
      }
      break;
    }
    case BrowserPurpose::FontFile:
      if (tool_.selected_item < doc_.project().items.size()) {
        ProjectItem it = doc_.project().items[tool_.selected_item];
        it.font = fs::absolute(path).string();
        editor::set_item(doc_, tool_.selected_item, it, "set font file");
      }
      break;
    case BrowserPurpose::LogoFile:
      if (tool_.selected_item < doc_.project().items.size()) {
        ProjectItem it = doc_.project().items[tool_.selected_item];
        it.svg = fs::absolute(path).lexically_normal();
        editor::set_item(doc_, tool_.selected_item, it, "set logo");
      }
      break;
    case BrowserPurpose::None: break;
  }
}

}  // namespace geotext::gui
