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

namespace {
fs::path recent_file() { return editor::default_recovery_path().parent_path() / "recent.txt"; }
}  // namespace

void EditorApp::message(const std::string& text, bool error) {
  status_ = text;
  status_error_ = error;
  if (!interactive_ && error) throw InputError(text);
}

void EditorApp::load_recent() {
  recent_.clear();
  std::ifstream in(recent_file());
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) recent_.emplace_back(line);
}

void EditorApp::push_recent(const fs::path& p) {
  if (p.empty()) return;
  fs::path a = fs::absolute(p);
  std::erase(recent_, a);
  recent_.insert(recent_.begin(), a);
  if (recent_.size() > 10) recent_.resize(10);
  std::string text;
  for (const auto& r : recent_) text += r.string() + "\n";
  try {
    std::error_code ec;
    fs::create_directories(recent_file().parent_path(), ec);
    save_file_atomic(recent_file(), text);
  } catch (const InputError&) {
    // The recent list is a convenience; failing to store it must not disturb the user.
  }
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
    push_recent(path);
    message("saved " + path.string());
  } catch (const InputError& e) {
    message(e.what(), true);
  }
}

// Nothing of the pipeline runs here: the export worker makes the output (docs/ARCHITECTURE.md,
// "The editor's threads") and take_export() plans and writes what it delivers.
void EditorApp::export_to(const fs::path& path, bool text_only) {
  try {
    std::vector<editor::ItemPreview> fronts;
    std::vector<ProjectItem> items =
        editor::buildable_items(doc_.project().items, previews_, nullptr, &fronts);
    if (text_only) {
      export_job_.request(editor::text_only_export_request(mesh_, items, std::move(fronts)));
    } else if (items.empty()) {
      write_planned_export(editor::base_mesh_plan(path));
      return;
    } else if (job_.busy() || patch_stale_ || requested_revision_ != doc_.revision()) {
      // The worker is building what the view will show: export that when it arrives.
      export_after_build_ = path;
      message("exporting " + path.string() + " when the build in progress finishes");
      return;
    } else if (!have_result_) {
      message("not exported: " + (build_error_.empty() ? std::string("the text did not build") : build_error_), true);
      return;
    } else {
      export_job_.request(
          editor::export_request(mesh_, std::make_shared<const PipelineResult>(built_)));
    }
    exporting_ = path;
    message("exporting " + path.string() + "...");
  } catch (const InputError& e) {
    message(e.what(), true);
  }
}

void EditorApp::take_export() {
  if (!exporting_) return;
  auto out = interactive_ ? export_job_.take() : export_job_.wait();
  if (!out) return;
  const fs::path path = *exporting_;
  exporting_.reset();
  if (!out->ok) {
    message("not exported: " + out->error, true);
    return;
  }
  editor::ExportPlan plan = editor::export_plan(path, std::move(out->result));
  if (!plan.valid_solid) {
    // Nothing invalid is written without the user's word (the CLI's --allow-intersections).
    pending_export_ = std::move(plan);
    return;
  }
  write_planned_export(plan);
}

void EditorApp::write_planned_export(const editor::ExportPlan& plan) {
  try {
    editor::write_export(*mesh_, plan);
    message("exported " + plan.path.string() + (plan.valid_solid ? "" : " (not a valid solid)"));
  } catch (const InputError& e) {
    message(e.what(), true);
  }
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
    case BrowserPurpose::None: break;
  }
}

}  // namespace geotext::gui
