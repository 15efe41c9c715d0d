#include "PngReader.h"

#include <png.h>

#include <bit>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <variant>
#include <vector>

#include "PngChunks.h"
#include "PngLimits.h"
#include "sg/io/FileIO.h"
#include "sg/state/Image.h"

namespace hes::png {

namespace {

// What libpng's callbacks touch. Plain data only: libpng reports an error by longjmp, which
// skips destructors, so no object with one may live in a frame that it unwinds.
struct ReadState {
  const unsigned char* bytes = nullptr;
  std::size_t size = 0;
  std::size_t position = 0;
  bool endOfFile = false;
  // The largest block libpng may allocate; see onMalloc().
  std::uint64_t allocationCap = 0;
  char message[256] = {};
};

// libpng as Debian builds it allocates whatever length an ancillary chunk claims (fuzz_png found
// a 60-byte file whose tEXt asked for 1.8 GB; png_set_chunk_malloc_max does not stop that), so
// its allocations go through here and those over the cap fail: the chunk is skipped with a
// warning, or the read fails. The pixels themselves live in the sg::Image, not in libpng.
png_voidp onMalloc(png_structp png, png_alloc_size_t size) {
  const auto* state = static_cast<const ReadState*>(png_get_mem_ptr(png));
  if (state && size > state->allocationCap) return nullptr;
  return std::malloc(size);
}

void onFree(png_structp, png_voidp p) {
  std::free(p);
}

void onError(png_structp png, png_const_charp message) {
  auto* state = static_cast<ReadState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message ? message : "libpng error");
  png_longjmp(png, 1);
}

// Warnings (an odd sRGB profile, a damaged ancillary chunk that is skipped) leave the pixels
// intact; OpenImageIO does not report them either.
void onWarning(png_structp, png_const_charp) {}

void onRead(png_structp png, png_bytep out, png_size_t count) {
  auto* state = static_cast<ReadState*>(png_get_io_ptr(png));
  if (count > state->size - state->position) {
    state->endOfFile = true;
    png_error(png, "the file ends early");
  }
  std::memcpy(out, state->bytes + state->position, count);
  state->position += count;
}

// The header as stored.
struct Header {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bitDepth = 0;
  int colorType = 0;
  bool transparency = false;  // a tRNS chunk: an alpha channel after expansion
};

// The pixels as they will be delivered after expansion.
struct Layout {
  int channels = 0;
  int bitDepth = 0;
  std::size_t rowBytes = 0;
};

// Each step that calls into libpng is a function of its own that sets the jump target and holds
// nothing with a destructor; each returns false when libpng reported an error. Never inlined, so
// that the jump lands in a frame of plain data and the caller's objects are never skipped.

[[gnu::noinline]] bool readHeader(png_structp png, png_infop info, Header& header) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  header.width = png_get_image_width(png, info);
  header.height = png_get_image_height(png, info);
  header.bitDepth = png_get_bit_depth(png, info);
  header.colorType = png_get_color_type(png, info);
  header.transparency = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  return true;
}

// The expansions OpenImageIO asks libpng for, so that both plugins give the same pixels.
[[gnu::noinline]] bool expand(png_structp png, png_infop info, const Header& header,
                              Layout& layout) {
  if (setjmp(png_jmpbuf(png))) return false;
  if (header.colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (header.colorType == PNG_COLOR_TYPE_GRAY && header.bitDepth < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  if (header.transparency) png_set_tRNS_to_alpha(png);
  if (header.bitDepth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  layout.channels = png_get_channels(png, info);
  layout.bitDepth = png_get_bit_depth(png, info);
  layout.rowBytes = png_get_rowbytes(png, info);
  return true;
}

[[gnu::noinline]] bool readRows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  return true;
}

[[gnu::noinline]] bool readEnd(png_structp png) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_end(png, nullptr);
  return true;
}

// Owns libpng's structures; lives in the frame above the ones libpng may jump out of.
struct PngReadStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngReadStruct() = default;
  PngReadStruct(const PngReadStruct&) = delete;
  PngReadStruct& operator=(const PngReadStruct&) = delete;
  ~PngReadStruct() {
    if (png) png_destroy_read_struct(&png, &info, nullptr);
  }
};

int channelsAfterExpansion(const Header& header) {
  int channels = 3;
  switch (header.colorType) {
    case PNG_COLOR_TYPE_GRAY:
      channels = 1;
      break;
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      channels = 2;
      break;
    case PNG_COLOR_TYPE_RGB_ALPHA:
      channels = 4;
      break;
    default:  // RGB and palette
      break;
  }
  return channels + (header.transparency ? 1 : 0);
}

int storedChannels(int colorType) {
  switch (colorType) {
    case PNG_COLOR_TYPE_GRAY:
    case PNG_COLOR_TYPE_PALETTE:
      return 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return 2;
    case PNG_COLOR_TYPE_RGB:
      return 3;
    default:
      return 4;
  }
}

sg::ImageResult libpngFailure(const ReadState& state, std::string_view bytes,
                              const std::string& name) {
  if (state.endOfFile)
    return sg::ImageResult::failure(
        sg::Diagnostic::atByte(name, std::int64_t(state.size),
                               "the file is truncated: it ends before the image does" +
                                   describeChunkAt(bytes, state.size)));
  std::string message = state.message;
  // libpng names the chunk of most of its complaints itself ("IHDR: CRC error").
  const std::optional<PngChunk> chunk = chunkAt(bytes, state.position ? state.position - 1 : 0);
  if (!chunk || chunk->type.empty() || message.rfind(chunk->type + ":", 0) != 0)
    message += describeChunkAt(bytes, state.position ? state.position - 1 : 0);
  return sg::ImageResult::failure(
      sg::Diagnostic::atByte(name, std::int64_t(state.position), std::move(message)));
}

// The most memory one ancillary chunk (text, a colour profile, decompressed) may take.
constexpr png_alloc_size_t kMaxChunkBytes = png_alloc_size_t(8) << 20;

// Deflate shrinks data at most about 1032 times: a header claiming more pixels than the file
// could hold even so is refused before anything is allocated for them.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

}  // namespace

sg::ImageResult readPng(std::string_view bytes, const std::string& name,
                        const sg::Options& options) {
  try {
    if (bytes.empty())
      return sg::ImageResult::failure(
          sg::Diagnostic::inFile(name, "the file is empty, not a PNG image"));
    if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
      return sg::ImageResult::failure(sg::Diagnostic::atByte(
          name, 0, "not a PNG image: the file does not start with the PNG signature"));

    ReadState state;
    state.bytes = reinterpret_cast<const unsigned char*>(bytes.data());
    state.size = bytes.size();
    PngReadStruct reader;
    state.allocationCap = kMaxChunkBytes;
    reader.png = png_create_read_struct_2(PNG_LIBPNG_VER_STRING, &state, onError, onWarning, &state,
                                          onMalloc, onFree);
    if (reader.png) reader.info = png_create_info_struct(reader.png);
    if (!reader.png || !reader.info)
      return sg::ImageResult::failure(
          sg::Diagnostic::inFile(name, "out of memory starting libpng"));
    png_set_read_fn(reader.png, &state, onRead);
    png_set_chunk_malloc_max(reader.png, kMaxChunkBytes);  // bounds zTXt, iCCP decompression

    Header header;
    if (!readHeader(reader.png, reader.info, header)) return libpngFailure(state, bytes, name);

    const int channels = channelsAfterExpansion(header);
    const int bitDepth = header.bitDepth == 16 ? 16 : 8;
    const sg::PixelType type = bitDepth == 16 ? sg::PixelType::UInt16 : sg::PixelType::UInt8;
    std::uint64_t pixelBytes = 0;
    const bool overflow =
        __builtin_mul_overflow(std::uint64_t(header.width), std::uint64_t(header.height),
                               &pixelBytes) ||
        __builtin_mul_overflow(pixelBytes, std::uint64_t(channels * bitDepth / 8), &pixelBytes);
    const std::uint64_t limit = maxImageBytes(options);
    const std::string size = std::to_string(header.width) + "x" + std::to_string(header.height);
    if (overflow || pixelBytes > limit)
      return sg::ImageResult::failure(
          sg::Diagnostic::atByte(name, 16,
                                 "image of " + size + " pixels with " + std::to_string(channels) +
                                     " channels needs more than the " + std::to_string(limit) +
                                     " bytes allowed (option image.maxBytes)"));
    const std::uint64_t storedRow =
        1 + (std::uint64_t(header.width) * std::uint64_t(storedChannels(header.colorType)) *
                 std::uint64_t(header.bitDepth) +
             7) /
                8;
    const std::uint64_t leastCompressed = storedRow * header.height / kMaxDeflateRatio;
    if (leastCompressed > bytes.size())
      return sg::ImageResult::failure(sg::Diagnostic::atByte(
          name, 16,
          "the header claims " + size + " pixels, which take at least " +
              std::to_string(leastCompressed) + " bytes compressed; the file has only " +
              std::to_string(bytes.size())));

    // Row buffers (two rows of up to 8 bytes a pixel) beside the ancillary chunks' limit.
    state.allocationCap = kMaxChunkBytes + std::uint64_t(header.width) * 16 + 4096;
    Layout layout;
    if (!expand(reader.png, reader.info, header, layout)) return libpngFailure(state, bytes, name);
    auto image = sg::Image::create(int(header.width), int(header.height), channels, type);
    if (layout.channels != channels || layout.bitDepth != bitDepth ||
        layout.rowBytes != image->rowBytes())
      return sg::ImageResult::failure(sg::Diagnostic::inFile(
          name, "libpng delivers " + std::to_string(layout.channels) + " channels of " +
                    std::to_string(layout.bitDepth) + " bits, not the expected " +
                    std::to_string(channels) + " of " + std::to_string(bitDepth)));

    // libpng decodes straight into the image, row by row.
    std::vector<png_bytep> rows(header.height);
    for (png_uint_32 y = 0; y < header.height; ++y)
      rows[y] = image->data.data() + std::size_t(y) * layout.rowBytes;
    if (!readRows(reader.png, rows.data())) return libpngFailure(state, bytes, name);

    // Chunks after the pixels (text, time) are not needed: a damaged ending only warns.
    std::vector<sg::Diagnostic> warnings;
    if (!readEnd(reader.png)) {
      const sg::ImageResult end = libpngFailure(state, bytes, name);
      sg::Diagnostic warning = end.error();
      warning.message = "after the pixels: " + warning.message + "; the image itself is whole";
      warnings.push_back(std::move(warning));
    }
    image->fileName = name;
    return sg::ImageResult::loaded(image, std::move(warnings));
  } catch (const std::bad_alloc&) {
    return sg::ImageResult::failure(sg::Diagnostic::inFile(name, "out of memory reading image"));
  } catch (const std::exception& e) {
    return sg::ImageResult::failure(
        sg::Diagnostic::inFile(name, std::string("cannot read image: ") + e.what()));
  }
}

sg::ImageResult readPngFile(const std::filesystem::path& file, const sg::Options& options) {
  const std::string name = file.string();
  try {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
      return sg::ImageResult::failure(sg::Diagnostic::inFile(name, "is a folder, not a file"));
    if (!std::filesystem::exists(file, ec)) return sg::ImageResult::notFound(name);
    auto bytes = sg::readFileBytes(file, kMaxFileBytes);
    if (auto* error = std::get_if<sg::Diagnostic>(&bytes))
      return sg::ImageResult::failure(std::move(*error));
    return readPng(std::get<std::string>(bytes), name, options);
  } catch (const std::bad_alloc&) {
    return sg::ImageResult::failure(sg::Diagnostic::inFile(name, "out of memory reading image"));
  } catch (const std::exception& e) {
    return sg::ImageResult::failure(
        sg::Diagnostic::inFile(name, std::string("cannot read image: ") + e.what()));
  }
}

}  // namespace hes::png
