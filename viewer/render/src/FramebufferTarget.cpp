#include "render/FramebufferTarget.h"

#include <epoxy/gl.h>

#include <cstring>
#include <vector>

namespace hes::render {

std::variant<std::unique_ptr<FramebufferTarget>, std::string> FramebufferTarget::create(
    int width, int height) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width <= 0 || height <= 0 || width > maxSize || height > maxSize) {
    return "a framebuffer of " + std::to_string(width) + "x" + std::to_string(height) +
           " is not possible (each side 1 to " + std::to_string(maxSize) + ")";
  }
  std::unique_ptr<FramebufferTarget> out(new FramebufferTarget());
  out->width_ = width;
  out->height_ = height;
  glGenFramebuffers(1, &out->framebuffer_);
  glGenRenderbuffers(1, &out->color_);
  glGenRenderbuffers(1, &out->depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, out->color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, out->depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, out->framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, out->color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            out->depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char code[16];
    std::snprintf(code, sizeof(code), "0x%04x", unsigned(status));
    return std::string("the framebuffer is not complete (status ") + code + ")";
  }
  return out;
}

FramebufferTarget::~FramebufferTarget() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (color_) glDeleteRenderbuffers(1, &color_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
}

void FramebufferTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
}

sg::ref_ptr<sg::Image> FramebufferTarget::readImage() {
  auto image = sg::Image::create(width_, height_, 3, sg::PixelType::UInt8);
  std::vector<std::uint8_t> rows(image->data.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  // GL reads bottom-up; an sg::Image starts at the top.
  const std::size_t row = image->rowBytes();
  for (int y = 0; y < height_; ++y) {
    std::memcpy(image->data.data() + std::size_t(y) * row,
                rows.data() + std::size_t(height_ - 1 - y) * row, row);
  }
  return image;
}

}  // namespace hes::render
