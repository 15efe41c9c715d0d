#include "ImageTestPatterns.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "ImageFileWriter.h"

namespace image_test {

namespace {
double valueAt(const sg::Image& image, std::size_t i) {
  switch (image.pixelType) {
    case sg::PixelType::UInt8:
      return image.data[i];
    case sg::PixelType::UInt16: {
      std::uint16_t v;
      std::memcpy(&v, image.data.data() + 2 * i, 2);
      return v;
    }
    case sg::PixelType::Float32: {
      float v;
      std::memcpy(&v, image.data.data() + 4 * i, 4);
      return v;
    }
  }
  return 0.0;
}
}  // namespace

sg::ref_ptr<sg::Image> gradient(int width, int height, int channels, sg::PixelType type) {
  auto image = sg::Image::create(width, height, channels, type);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        // In [0, 1), without a wrap (a sharp edge would make JPEG ring): x rises left to
        // right, y top to bottom, each channel a little offset.
        const double t = 0.6 * x / std::max(1, width - 1) + 0.3 * y / std::max(1, height - 1) +
                         0.1 * c / channels;
        switch (type) {
          case sg::PixelType::UInt8:
            image->pixel<std::uint8_t>(x, y)[c] = std::uint8_t(std::lround(t * 255));
            break;
          case sg::PixelType::UInt16:
            image->pixel<std::uint16_t>(x, y)[c] = std::uint16_t(std::lround(t * 65535));
            break;
          case sg::PixelType::Float32:
            // Past 1 and below 0 too: float formats must keep what 8 bits cannot.
            image->pixel<float>(x, y)[c] = float(t * 4.0 - 1.0);
            break;
        }
      }
  return image;
}

double maxDifference(const sg::Image& a, const sg::Image& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels ||
      a.pixelType != b.pixelType || a.data.size() != b.data.size())
    return std::numeric_limits<double>::infinity();
  const std::size_t n = std::size_t(a.width) * std::size_t(a.height) * std::size_t(a.channels);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    worst = std::max(worst, std::abs(valueAt(a, i) - valueAt(b, i)));
  return worst;
}

std::filesystem::path writeSamplePng(const std::filesystem::path& folder) {
  const auto file = folder / "sample.png";
  sg::WriteResult w =
      hes::image::writeImageFile(*gradient(64, 48, 3, sg::PixelType::UInt8), file, {});
  EXPECT_TRUE(w.ok()) << w.message();
  return file;
}

}  // namespace image_test
