#include "PngReaderWriter.h"

#include "PngReader.h"
#include "PngWriter.h"
#include "sg/io/Plugin.h"
#include "sg/state/Image.h"

namespace hes::png {

std::vector<sg::FormatInfo> PngReaderWriter::formats() const {
  sg::FormatInfo f;
  f.extension = "png";
  f.description = "PNG image";
  f.readsImages = true;
  f.writesImages = true;
  return {f};
}

sg::ImageResult PngReaderWriter::readImage(const std::filesystem::path& file,
                                           const sg::Options& options) const {
  return readPngFile(file, options);
}

sg::WriteResult PngReaderWriter::writeImage(const sg::Image& image,
                                            const std::filesystem::path& file,
                                            const sg::Options& options) const {
  return writePngFile(image, file, options);
}

}  // namespace hes::png

HES_PLUGIN(HES_PLUGIN_READER_WRITER, "png", "png", "PNG images through libpng",
           hes::png::PngReaderWriter)
