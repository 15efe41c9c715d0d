#include "ImageFileWriter.h"

#include <OpenImageIO/imageio.h>

#include "OiioPixelType.h"

#include <exception>
#include <new>

#include "sg/io/Registry.h"
#include "sg/state/Image.h"

namespace hes::image {

namespace {

// What the file will store. OpenImageIO would silently pick 8 bits for float PNG; 16 keeps more.
OIIO::TypeDesc storedType(const std::string& extension, sg::PixelType type) {
  if (extension == "jpg" || extension == "jpeg") return OIIO::TypeDesc::UINT8;
  if (extension == "png")
    return type == sg::PixelType::UInt8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16;
  if (extension == "exr")
    return type == sg::PixelType::Float32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF;
  return oiioType(type);
}

std::string oiioMessage(std::string message, const char* fallback) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    message.pop_back();
  return message.empty() ? std::string(fallback) : message;
}

sg::WriteResult fail(const std::string& name, std::string message) {
  return sg::WriteResult::failure(sg::Diagnostic::inFile(name, std::move(message)));
}

}  // namespace

sg::WriteResult writeImageFile(const sg::Image& image, const std::filesystem::path& file,
                               const sg::Options& options) {
  const std::string name = file.string();
  try {
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0 || image.empty())
      return fail(name, "cannot write an empty image (" + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + ", " + std::to_string(image.channels) +
                            " channels, no pixels)");
    if (image.data.size() != image.rowBytes() * std::size_t(image.height))
      return fail(name, "image pixel data holds " + std::to_string(image.data.size()) +
                            " bytes, its size says " +
                            std::to_string(image.rowBytes() * std::size_t(image.height)));
    const std::string extension = sg::extensionOf(file);
    auto out = OIIO::ImageOutput::create(name);
    if (!out) return fail(name, oiioMessage(OIIO::geterror(), "OpenImageIO has no writer for it"));
    sg::WriteResult result = sg::WriteResult::written();
    if ((extension == "jpg" || extension == "jpeg") && (image.channels == 2 || image.channels > 3))
      result.warnings.push_back(
          sg::Diagnostic::inFile(name, "JPEG stores no alpha: only the colour channels of the " +
                                           std::to_string(image.channels) + " were written"));
    OIIO::ImageSpec spec(image.width, image.height, image.channels,
                         storedType(extension, image.pixelType));
    // sg::Image holds straight alpha (as the reader gives it): write it as it is.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    // zlib's level 6 (the usual default) spends most of the time of writing a texture for a
    // tenth of its size; level 1 writes the liver's two 1024 x 1774 maps in a third of the time.
    // Options "png.compressionLevel" (0-9) chooses another.
    if (extension == "png") {
      spec.attribute("png:compressionLevel", int(options.getDouble("png.compressionLevel", 1)));
    }
    if (!out->open(name, spec))
      return fail(name, oiioMessage(out->geterror(), "OpenImageIO could not create the file"));
    const bool wrote = out->write_image(oiioType(image.pixelType), image.data.data());
    const std::string writeError = wrote ? std::string() : out->geterror();
    const bool closed = out->close();
    if (!wrote) return fail(name, oiioMessage(writeError, "OpenImageIO could not write pixels"));
    if (!closed) return fail(name, oiioMessage(out->geterror(), "OpenImageIO could not finish"));
    return result;
  } catch (const std::bad_alloc&) {
    return fail(name, "out of memory writing image");
  } catch (const std::exception& e) {
    return fail(name, std::string("cannot write image: ") + e.what());
  }
}

}  // namespace hes::image
