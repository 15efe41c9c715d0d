#include "render/ScreenCapture.h"

#include <epoxy/gl.h>

#include <cstring>
#include <vector>

namespace hes::render {

sg::ref_ptr<sg::Image> captureBackBuffer(int width, int height) {
  auto image = sg::Image::create(width, height, 3, sg::PixelType::UInt8);
  std::vector<std::uint8_t> rows(image->data.size());
  GLint previousRead = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previousRead));
  // GL reads bottom-up; an sg::Image starts at the top.
  const std::size_t row = image->rowBytes();
  for (int y = 0; y < height; ++y) {
    std::memcpy(image->data.data() + std::size_t(y) * row,
                rows.data() + std::size_t(height - 1 - y) * row, row);
  }
  return image;
}

}  // namespace hes::render
