#include "PngTestFiles.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <random>
#include <stdexcept>

namespace png_test {

sg::ref_ptr<sg::Image> gradient(int width, int height, int channels, sg::PixelType type) {
  auto image = sg::Image::create(width, height, channels, type);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        const unsigned v = unsigned(x * 7 + y * 31 + c * 67);
        if (type == sg::PixelType::UInt8)
          image->pixel<std::uint8_t>(x, y)[c] = std::uint8_t(v);
        else if (type == sg::PixelType::UInt16)
          image->pixel<std::uint16_t>(x, y)[c] = std::uint16_t(v * 263u + 1u);
        else
          image->pixel<float>(x, y)[c] = float(v % 256u) / 255.0f;
      }
  return image;
}

namespace {

struct Sink {
  std::string* out = nullptr;
  bool failed = false;
};

void onWrite(png_structp png, png_bytep data, png_size_t count) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  try {
    sink->out->append(reinterpret_cast<const char*>(data), count);
  } catch (...) {
    sink->failed = true;
  }
  if (sink->failed) png_error(png, "out of memory");
}

void onFlush(png_structp) {}

// Plain data for the setjmp frame.
struct RawSettings {
  int width, height, bitDepth, colorType, interlace;
  png_colorp palette;
  int paletteSize;
  png_bytep paletteAlpha;
  int paletteAlphaSize;
  png_color_16* transparent;
  png_bytepp rows;
};

[[gnu::noinline]] bool encode(png_structp png, png_infop info, const RawSettings& s) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, png_uint_32(s.width), png_uint_32(s.height), s.bitDepth, s.colorType,
               s.interlace, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (s.paletteSize) png_set_PLTE(png, info, s.palette, s.paletteSize);
  if (s.paletteAlphaSize || s.transparent)
    png_set_tRNS(png, info, s.paletteAlpha, s.paletteAlphaSize, s.transparent);
  png_write_info(png, info);
  png_write_image(png, s.rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

std::string encodeRaw(const RawPng& raw) {
  std::string out;
  Sink sink{&out};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) throw std::runtime_error("libpng would not start");
  png_set_write_fn(png, &sink, onWrite, onFlush);
  std::vector<png_color> palette;
  for (std::size_t i = 0; i + 2 < raw.palette.size(); i += 3)
    palette.push_back({raw.palette[i], raw.palette[i + 1], raw.palette[i + 2]});
  std::vector<std::uint8_t> alpha = raw.paletteAlpha;
  png_color_16 transparent{};
  if (raw.transparentGrey >= 0) transparent.gray = png_uint_16(raw.transparentGrey);
  if (raw.transparentRgb) transparent = png_color_16{0, 1, 2, 3, 0};
  std::vector<std::vector<std::uint8_t>> rows = raw.rows;
  std::vector<png_bytep> rowPointers;
  for (auto& row : rows)
    rowPointers.push_back(row.data());
  RawSettings s{raw.width,
                raw.height,
                raw.bitDepth,
                raw.colorType,
                raw.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                palette.data(),
                int(palette.size()),
                alpha.empty() ? nullptr : alpha.data(),
                int(alpha.size()),
                (raw.transparentGrey >= 0 || raw.transparentRgb) ? &transparent : nullptr,
                rowPointers.data()};
  const bool ok = encode(png, info, s);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error("libpng could not write the test file");
  return out;
}

RawPng randomRaw(int width, int height, int bitDepth, int colorType, int samples, unsigned seed) {
  RawPng raw;
  raw.width = width;
  raw.height = height;
  raw.bitDepth = bitDepth;
  raw.colorType = colorType;
  std::mt19937 random(seed);
  const std::size_t rowBytes = (std::size_t(width) * std::size_t(samples * bitDepth) + 7) / 8;
  for (int y = 0; y < height; ++y) {
    std::vector<std::uint8_t> row(rowBytes);
    for (auto& b : row)
      b = std::uint8_t(random());
    raw.rows.push_back(std::move(row));
  }
  return raw;
}

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k)
      crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string bigEndian(std::uint32_t v) {
  return {char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff), char(v & 0xff)};
}

std::string chunk(const std::string& type, const std::string& data) {
  return bigEndian(std::uint32_t(data.size())) + type + data + bigEndian(crc32(type + data));
}

std::string signature() {
  return std::string("\x89PNG\r\n\x1a\n", 8);
}

std::string pngClaiming(std::uint32_t width, std::uint32_t height) {
  const std::string ihdr = bigEndian(width) + bigEndian(height) + std::string("\x08\x02\0\0\0", 5);
  return signature() + chunk("IHDR", ihdr) + chunk("IDAT", std::string(16, '\0')) +
         chunk("IEND", "");
}

std::string differences(const sg::Image& a, const sg::Image& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels ||
      a.pixelType != b.pixelType)
    return "layouts differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) + "x" +
           std::to_string(a.channels) + " type " + std::to_string(int(a.pixelType)) + " vs " +
           std::to_string(b.width) + "x" + std::to_string(b.height) + "x" +
           std::to_string(b.channels) + " type " + std::to_string(int(b.pixelType));
  if (a.data.size() != b.data.size()) return "pixel buffers differ in size";
  for (std::size_t i = 0; i < a.data.size(); ++i)
    if (a.data[i] != b.data[i])
      return "first differing byte " + std::to_string(i) + ": " + std::to_string(a.data[i]) +
             " vs " + std::to_string(b.data[i]);
  return {};
}

}  // namespace png_test
