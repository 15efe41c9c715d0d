#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sg/core/Inherit.h"
#include "sg/core/Object.h"

namespace sg {

enum class PixelType : std::uint8_t { UInt8, UInt16, Float32 };

std::size_t bytesPerChannel(PixelType type);

// Pixels in rows from the top, channels interleaved. `fileName` is where the image came from or
// should be written beside a scene file; it may be set without pixels (a reference only).
class Image : public Inherit<Object, Image> {
 public:
  Image() = default;
  Image(int width, int height, int channels, PixelType type);

  int width = 0;
  int height = 0;
  int channels = 0;
  PixelType pixelType = PixelType::UInt8;
  std::vector<std::uint8_t> data;
  std::string fileName;

  std::size_t rowBytes() const;
  bool empty() const { return data.empty(); }
  void allocate(int w, int h, int c, PixelType type);
  // Whoever changes the pixels in place calls dirty(): the renderer re-uploads a texture whose
  // image's revision moved on since its last upload (as Geometry's).
  void dirty() { ++revision_; }
  std::uint64_t revision() const { return revision_; }
  template <class T>
  T* pixel(int x, int y) {
    return reinterpret_cast<T*>(data.data() + std::size_t(y) * rowBytes() +
                                std::size_t(x) * std::size_t(channels) *
                                    bytesPerChannel(pixelType));
  }

 private:
  std::uint64_t revision_ = 0;
};

}  // namespace sg
