#pragma once

#include <memory>
#include <string>
#include <variant>

#include "sg/core/ref_ptr.h"
#include "sg/state/Image.h"

namespace hes::render {

// An offscreen framebuffer of width x height: an RGBA8 colour and a 24-bit depth renderbuffer
// with 8 stencil bits (interlaced stereo masks rows with them),
// in the GL context current at creation. A window's default framebuffer can stand in for it.
class FramebufferTarget {
 public:
  static std::variant<std::unique_ptr<FramebufferTarget>, std::string> create(int width,
                                                                              int height);
  ~FramebufferTarget();
  FramebufferTarget(const FramebufferTarget&) = delete;
  FramebufferTarget& operator=(const FramebufferTarget&) = delete;

  // Makes this the framebuffer that draws go to.
  void bind();
  int width() const { return width_; }
  int height() const { return height_; }

  // The colour buffer as an RGB8 image, top row first.
  sg::ref_ptr<sg::Image> readImage();

 private:
  FramebufferTarget() = default;
  int width_ = 0;
  int height_ = 0;
  unsigned framebuffer_ = 0;
  unsigned color_ = 0;
  unsigned depth_ = 0;
};

}  // namespace hes::render
