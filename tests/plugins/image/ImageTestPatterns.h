#pragma once

#include <filesystem>

#include "sg/core/ref_ptr.h"
#include "sg/state/Image.h"

namespace image_test {

// A smooth gradient over x, y and channel: every value differs from its neighbours, so a swapped
// row, channel or byte order shows, and lossy codecs stay close to it.
sg::ref_ptr<sg::Image> gradient(int width, int height, int channels, sg::PixelType type);

// Largest absolute difference of two images of one layout, in the units of the pixel type
// (levels for integers). Infinity when the layouts differ.
double maxDifference(const sg::Image& a, const sg::Image& b);

// A valid PNG written through the plugin, for tests that then break it.
std::filesystem::path writeSamplePng(const std::filesystem::path& folder);

}  // namespace image_test
