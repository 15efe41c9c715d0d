#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sg/core/ref_ptr.h"
#include "sg/state/Image.h"

namespace png_test {

// A gradient over x, y and channel in which neighbours differ, so a swapped row, channel or
// byte order shows. 16-bit values use both bytes.
sg::ref_ptr<sg::Image> gradient(int width, int height, int channels, sg::PixelType type);

// A PNG as libpng writes it from rows of stored samples (big-endian 16-bit, packed low bit
// depths), for layouts the plugin's writer never produces.
struct RawPng {
  int width = 0;
  int height = 0;
  int bitDepth = 8;
  int colorType = 0;  // PNG_COLOR_TYPE_*
  bool interlaced = false;
  std::vector<std::vector<std::uint8_t>> rows;
  std::vector<std::uint8_t> palette;       // RGB triples
  std::vector<std::uint8_t> paletteAlpha;  // tRNS for a palette
  int transparentGrey = -1;                // tRNS for grey: this sample value is transparent
  bool transparentRgb = false;             // tRNS for RGB: (1, 2, 3) is transparent
};
std::string encodeRaw(const RawPng& png);

// Rows of pseudo-random samples of `bitDepth` bits, `samples` per pixel, packed as PNG packs.
RawPng randomRaw(int width, int height, int bitDepth, int colorType, int samples, unsigned seed);

// PNG chunk plumbing for hand-made broken files.
std::uint32_t crc32(const std::string& bytes);
std::string bigEndian(std::uint32_t v);
std::string chunk(const std::string& type, const std::string& data);
std::string signature();
// A well-formed header claiming width x height 8-bit RGB, a token of pixel data, and IEND.
std::string pngClaiming(std::uint32_t width, std::uint32_t height);

// Exact equality of two images' layout and pixels; the message says what differs.
std::string differences(const sg::Image& a, const sg::Image& b);

}  // namespace png_test
