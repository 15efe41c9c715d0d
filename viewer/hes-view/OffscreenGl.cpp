#include "OffscreenGl.h"

namespace hes {

std::unique_ptr<OffscreenGl> OffscreenGl::create(const ImageSize& size, std::ostream& err) {
  auto gl = std::make_unique<OffscreenGl>();
  auto context = render::EglSurfacelessContext::create();
  if (auto* why = std::get_if<std::string>(&context)) {
    err << "hes-view: no offscreen OpenGL context: " << *why << "\n";
    return nullptr;
  }
  gl->context = std::move(std::get<std::unique_ptr<render::EglSurfacelessContext>>(context));
  auto target = render::FramebufferTarget::create(size.width, size.height);
  if (auto* why = std::get_if<std::string>(&target)) {
    err << "hes-view: " << *why << "\n";
    return nullptr;
  }
  gl->target = std::move(std::get<std::unique_ptr<render::FramebufferTarget>>(target));
  auto renderer = render::Renderer::create();
  if (auto* why = std::get_if<std::string>(&renderer)) {
    err << "hes-view: " << *why << "\n";
    return nullptr;
  }
  gl->renderer = std::move(std::get<std::unique_ptr<render::Renderer>>(renderer));
  gl->target->bind();
  return gl;
}

}  // namespace hes
