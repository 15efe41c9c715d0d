#pragma once

#include <memory>
#include <string>
#include <variant>

namespace hes::render {

// An OpenGL 3.3 core context with no window and no display, through EGL's Mesa surfaceless
// platform: what tests and `hes-view --offscreen` draw with on a machine without a GPU or an X
// server. Draw into a FramebufferTarget; the context has no default framebuffer.
class EglSurfacelessContext {
 public:
  // The context, made current on this thread; or why there is none (no libEGL, no surfaceless
  // platform, no 3.3 core context).
  static std::variant<std::unique_ptr<EglSurfacelessContext>, std::string> create();
  ~EglSurfacelessContext();
  EglSurfacelessContext(const EglSurfacelessContext&) = delete;
  EglSurfacelessContext& operator=(const EglSurfacelessContext&) = delete;

  bool makeCurrent();

 private:
  EglSurfacelessContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace hes::render
