#pragma once

#include <memory>
#include <ostream>

#include "ImageSize.h"
#include "render/EglSurfacelessContext.h"
#include "render/FramebufferTarget.h"
#include "render/Renderer.h"

namespace hes {

// What every offscreen command needs: an EGL surfaceless context, a framebuffer of the size,
// bound, and a renderer in that context. Members go in reverse order: the renderer's GL objects
// before the framebuffer, the framebuffer before the context.
struct OffscreenGl {
  std::unique_ptr<render::EglSurfacelessContext> context;
  std::unique_ptr<render::FramebufferTarget> target;
  std::unique_ptr<render::Renderer> renderer;

  // Null, with the reason on `err` (hes-view's words), when any of them fails.
  static std::unique_ptr<OffscreenGl> create(const ImageSize& size, std::ostream& err);
};

}  // namespace hes
