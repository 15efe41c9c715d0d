#include "ImageReaderWriter.h"

#include "ImageFileReader.h"
#include "ImageFileWriter.h"
#include "sg/io/Plugin.h"
#include "sg/state/Image.h"

namespace hes::image {

std::vector<sg::FormatInfo> ImageReaderWriter::formats() const {
  const std::pair<const char*, const char*> known[] = {
      {"jpg", "JPEG image"},  {"jpeg", "JPEG image"},   {"tif", "TIFF image"},
      {"tiff", "TIFF image"}, {"exr", "OpenEXR image"},
  };
  std::vector<sg::FormatInfo> list;
  for (const auto& [extension, description] : known) {
    sg::FormatInfo f;
    f.extension = extension;
    f.description = description;
    f.readsImages = true;
    f.writesImages = true;
    list.push_back(f);
  }
  return list;
}

sg::ImageResult ImageReaderWriter::readImage(const std::filesystem::path& file,
                                             const sg::Options& options) const {
  return readImageFile(file, options);
}

sg::WriteResult ImageReaderWriter::writeImage(const sg::Image& image,
                                              const std::filesystem::path& file,
                                              const sg::Options& options) const {
  return writeImageFile(image, file, options);
}

}  // namespace hes::image

// PNG is the png plugin's (libpng alone loads far faster than OpenImageIO); readImageFile() and
// writeImageFile() still take PNG when called directly. The Registry opens every plugin that
// names an extension, so naming png here too would load OpenImageIO for every texture again.
HES_PLUGIN(HES_PLUGIN_READER_WRITER, "image", "jpg jpeg tif tiff exr", "Images through OpenImageIO",
           hes::image::ImageReaderWriter)
