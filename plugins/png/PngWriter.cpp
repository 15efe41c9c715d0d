#include "PngWriter.h"

#include <png.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <new>
#include <optional>
#include <system_error>
#include <vector>

#include "sg/state/Image.h"

namespace hes::png {

namespace {

// What libpng's callbacks touch; see PngReader.cpp for why it is plain data.
struct WriteState {
  std::string* out = nullptr;
  bool outOfMemory = false;
  char message[256] = {};
};

void onError(png_structp png, png_const_charp message) {
  auto* state = static_cast<WriteState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message ? message : "libpng error");
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

void onWrite(png_structp png, png_bytep data, png_size_t count) {
  auto* state = static_cast<WriteState*>(png_get_io_ptr(png));
  try {
    state->out->append(reinterpret_cast<const char*>(data), count);
  } catch (...) {
    state->outOfMemory = true;  // png_error must not be called from inside a handler
  }
  if (state->outOfMemory) png_error(png, "out of memory holding the encoded image");
}

void onFlush(png_structp) {}

struct Settings {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bitDepth = 8;
  int colorType = PNG_COLOR_TYPE_RGB;
  int level = kDefaultCompressionLevel;
  int filters = PNG_FILTER_AVG;
};

// Sets the jump target and holds nothing with a destructor; false when libpng reported an error.
[[gnu::noinline]] bool encode(png_structp png, png_infop info, const Settings& s, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, s.width, s.height, s.bitDepth, s.colorType, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, s.level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, s.filters);
  png_write_info(png, info);
  if (s.bitDepth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

struct PngWriteStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngWriteStruct() = default;
  PngWriteStruct(const PngWriteStruct&) = delete;
  PngWriteStruct& operator=(const PngWriteStruct&) = delete;
  ~PngWriteStruct() {
    if (png) png_destroy_write_struct(&png, &info);
  }
};

int colorTypeFor(int channels) {
  switch (channels) {
    case 1:
      return PNG_COLOR_TYPE_GRAY;
    case 2:
      return PNG_COLOR_TYPE_GRAY_ALPHA;
    case 3:
      return PNG_COLOR_TYPE_RGB;
    default:
      return PNG_COLOR_TYPE_RGB_ALPHA;
  }
}

std::uint16_t toSixteenBits(float v) {
  if (!(v > 0.0f)) return 0;  // NaN too
  if (v >= 1.0f) return 65535;
  return std::uint16_t(std::lround(double(v) * 65535.0));
}

std::optional<int> filtersNamed(const std::string& name) {
  if (name == "none") return PNG_FILTER_NONE;
  if (name == "sub") return PNG_FILTER_SUB;
  if (name == "up") return PNG_FILTER_UP;
  if (name == "average") return PNG_FILTER_AVG;
  if (name == "paeth") return PNG_FILTER_PAETH;
  if (name == "all") return PNG_ALL_FILTERS;
  return std::nullopt;
}

sg::Diagnostic fail(const std::string& name, std::string message) {
  return sg::Diagnostic::inFile(name, std::move(message));
}

}  // namespace

std::variant<std::string, sg::Diagnostic> encodePng(const sg::Image& image, const std::string& name,
                                                    const sg::Options& options) {
  try {
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0 || image.empty())
      return fail(name, "cannot write an empty image (" + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + ", " + std::to_string(image.channels) +
                            " channels, no pixels)");
    if (image.channels > 4)
      return fail(name, "PNG holds 1 to 4 channels (grey, grey+alpha, RGB, RGBA); the image has " +
                            std::to_string(image.channels) + " channels");
    const std::size_t rowBytes = image.rowBytes();
    if (image.data.size() != rowBytes * std::size_t(image.height))
      return fail(name, "image pixel data holds " + std::to_string(image.data.size()) +
                            " bytes, its size says " +
                            std::to_string(rowBytes * std::size_t(image.height)));
    if (image.width > 0x7fffffff || image.height > 0x7fffffff)
      return fail(name, "image too large for PNG");

    Settings settings;
    settings.width = png_uint_32(image.width);
    settings.height = png_uint_32(image.height);
    settings.colorType = colorTypeFor(image.channels);
    settings.bitDepth = image.pixelType == sg::PixelType::UInt8 ? 8 : 16;
    const double level = options.getDouble("png.compressionLevel", kDefaultCompressionLevel);
    settings.level =
        std::isfinite(level) ? int(std::clamp(level, 0.0, 9.0)) : kDefaultCompressionLevel;
    const std::optional<int> filters =
        filtersNamed(options.getString("png.filter", kDefaultFilter));
    if (!filters)
      return fail(name, "unknown png.filter '" + options.getString("png.filter", "") +
                            "' (none, sub, up, average, paeth or all)");
    settings.filters = *filters;

    // Float has no PNG form: 16 bits, clamped, in a buffer of its own. Other types are handed to
    // libpng where they lie.
    std::vector<std::uint16_t> converted;
    const std::uint8_t* pixels = image.data.data();
    std::size_t stride = rowBytes;
    if (image.pixelType == sg::PixelType::Float32) {
      const std::size_t count =
          std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels);
      converted.resize(count);
      for (std::size_t i = 0; i < count; ++i) {
        float v;
        std::memcpy(&v, image.data.data() + 4 * i, 4);
        converted[i] = toSixteenBits(v);
      }
      pixels = reinterpret_cast<const std::uint8_t*>(converted.data());
      stride = std::size_t(image.width) * std::size_t(image.channels) * 2;
    }
    // libpng copies each row before transforming it, so the const pixels are never written.
    std::vector<png_bytep> rows(std::size_t(image.height));
    for (std::size_t y = 0; y < rows.size(); ++y)
      rows[y] = const_cast<png_bytep>(pixels + y * stride);

    std::string out;
    out.reserve(image.data.size() / 2 + 1024);
    WriteState state;
    state.out = &out;
    PngWriteStruct writer;
    writer.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onError, onWarning);
    if (writer.png) writer.info = png_create_info_struct(writer.png);
    if (!writer.png || !writer.info) return fail(name, "out of memory starting libpng");
    png_set_write_fn(writer.png, &state, onWrite, onFlush);
    if (!encode(writer.png, writer.info, settings, rows.data()))
      return fail(name, std::string("cannot encode PNG: ") + state.message);
    return out;
  } catch (const std::bad_alloc&) {
    return fail(name, "out of memory writing image");
  } catch (const std::exception& e) {
    return fail(name, std::string("cannot write image: ") + e.what());
  }
}

sg::WriteResult writePngFile(const sg::Image& image, const std::filesystem::path& file,
                             const sg::Options& options) {
  const std::string name = file.string();
  try {
    auto encoded = encodePng(image, name, options);
    if (auto* error = std::get_if<sg::Diagnostic>(&encoded))
      return sg::WriteResult::failure(std::move(*error));
    const std::string& bytes = std::get<std::string>(encoded);
    bool written = false;
    {
      std::ofstream out(file, std::ios::binary | std::ios::trunc);
      if (!out)
        return sg::WriteResult::failure(
            fail(name, std::string("cannot create the file: ") + std::strerror(errno)));
      out.write(bytes.data(), std::streamsize(bytes.size()));
      out.close();
      written = bool(out);
    }
    if (!written) {
      const int why = errno;
      std::error_code ec;
      std::filesystem::remove(file, ec);
      return sg::WriteResult::failure(
          fail(name, std::string("cannot write the file: ") + std::strerror(why)));
    }
    return sg::WriteResult::written();
  } catch (const std::bad_alloc&) {
    return sg::WriteResult::failure(fail(name, "out of memory writing image"));
  } catch (const std::exception& e) {
    return sg::WriteResult::failure(fail(name, std::string("cannot write image: ") + e.what()));
  }
}

}  // namespace hes::png
