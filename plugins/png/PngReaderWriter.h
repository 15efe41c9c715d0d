#pragma once

#include "sg/io/ReaderWriter.h"

namespace hes::png {

// The "png" plugin: PNG images through libpng, read into and written from sg::Image with the
// conventions of the image plugin, which handles the other image formats. It pulls in libpng and
// zlib only, so a scene's textures load without OpenImageIO's libraries.
class PngReaderWriter : public sg::Inherit<sg::ReaderWriter, PngReaderWriter> {
 public:
  std::vector<sg::FormatInfo> formats() const override;
  sg::ImageResult readImage(const std::filesystem::path& file,
                            const sg::Options& options) const override;
  sg::WriteResult writeImage(const sg::Image& image, const std::filesystem::path& file,
                             const sg::Options& options) const override;
};

}  // namespace hes::png
