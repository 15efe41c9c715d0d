#include "sg/state/Image.h"

namespace sg {

std::size_t bytesPerChannel(PixelType type) {
  switch (type) {
    case PixelType::UInt8:
      return 1;
    case PixelType::UInt16:
      return 2;
    case PixelType::Float32:
      return 4;
  }
  return 1;
}

Image::Image(int w, int h, int c, PixelType type) {
  allocate(w, h, c, type);
}

std::size_t Image::rowBytes() const {
  return std::size_t(width) * std::size_t(channels) * bytesPerChannel(pixelType);
}

void Image::allocate(int w, int h, int c, PixelType type) {
  width = w;
  height = h;
  channels = c;
  pixelType = type;
  data.assign(rowBytes() * std::size_t(h), 0);
}

}  // namespace sg
