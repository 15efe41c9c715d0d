#include "ImageFileReader.h"

#include <OpenImageIO/imageio.h>

#include "OiioPixelType.h"

#include <exception>
#include <limits>
#include <new>

#include "sg/state/Image.h"

namespace hes::image {

namespace {

sg::PixelType pixelTypeFor(OIIO::TypeDesc stored) {
  if (stored == OIIO::TypeDesc::UINT8) return sg::PixelType::UInt8;
  if (stored == OIIO::TypeDesc::UINT16) return sg::PixelType::UInt16;
  // Signed and wider integers are normalised by OpenImageIO ([-1,1] or [0,1]); float keeps the
  // sign and the range that neither 8 nor 16 unsigned bits could.
  return sg::PixelType::Float32;
}

std::string oiioMessage(std::string message, const char* fallback) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    message.pop_back();
  return message.empty() ? std::string(fallback) : message;
}

std::uint64_t maxBytes(const sg::Options& options) {
  const double v = options.getDouble("image.maxBytes", double(kDefaultMaxImageBytes));
  if (!(v > 0.0)) return kDefaultMaxImageBytes;
  if (v >= 1.8e19) return std::numeric_limits<std::uint64_t>::max();
  return std::uint64_t(v);
}

sg::ImageResult readOpened(OIIO::ImageInput& in, const std::string& name,
                           const sg::Options& options) {
  const OIIO::ImageSpec& spec = in.spec();
  if (spec.deep)
    return sg::ImageResult::failure(
        sg::Diagnostic::inFile(name, "deep images (several samples per pixel) are not supported"));
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    return sg::ImageResult::failure(
        sg::Diagnostic::inFile(name, "image has no pixels (" + std::to_string(spec.width) + "x" +
                                         std::to_string(spec.height) + ", " +
                                         std::to_string(spec.nchannels) + " channels)"));
  if (spec.depth > 1)
    return sg::ImageResult::failure(sg::Diagnostic::inFile(
        name, "volume images (depth " + std::to_string(spec.depth) + ") are not supported"));

  const sg::PixelType type = pixelTypeFor(spec.format);
  std::uint64_t bytes = 0;
  const bool overflow =
      __builtin_mul_overflow(std::uint64_t(spec.width), std::uint64_t(spec.height), &bytes) ||
      __builtin_mul_overflow(bytes, std::uint64_t(spec.nchannels), &bytes) ||
      __builtin_mul_overflow(bytes, std::uint64_t(sg::bytesPerChannel(type)), &bytes);
  const std::uint64_t limit = maxBytes(options);
  if (overflow || bytes > limit)
    return sg::ImageResult::failure(sg::Diagnostic::inFile(
        name, "image of " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                  " pixels with " + std::to_string(spec.nchannels) +
                  " channels needs more than the " + std::to_string(limit) +
                  " bytes allowed (option image.maxBytes)"));

  auto image = sg::Image::create(spec.width, spec.height, spec.nchannels, type);
  if (!in.read_image(0, 0, 0, spec.nchannels, oiioType(type), image->data.data()))
    return sg::ImageResult::failure(sg::Diagnostic::inFile(
        name, oiioMessage(in.geterror(), "OpenImageIO could not read the pixels")));
  image->fileName = name;
  return sg::ImageResult::loaded(image);
}

}  // namespace

sg::ImageResult readImageFile(const std::filesystem::path& file, const sg::Options& options) {
  const std::string name = file.string();
  try {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
      return sg::ImageResult::failure(sg::Diagnostic::inFile(name, "is a folder, not a file"));
    if (!std::filesystem::exists(file, ec)) return sg::ImageResult::notFound(name);
    // Straight alpha as stored: OpenImageIO would otherwise premultiply PNG and TIFF colours.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(name, &config);
    if (!in)
      return sg::ImageResult::failure(sg::Diagnostic::inFile(
          name, oiioMessage(OIIO::geterror(), "OpenImageIO could not open the file")));
    sg::ImageResult result = readOpened(*in, name, options);
    in->close();
    return result;
  } catch (const std::bad_alloc&) {
    return sg::ImageResult::failure(sg::Diagnostic::inFile(name, "out of memory reading image"));
  } catch (const std::exception& e) {
    return sg::ImageResult::failure(
        sg::Diagnostic::inFile(name, std::string("cannot read image: ") + e.what()));
  }
}

}  // namespace hes::image
