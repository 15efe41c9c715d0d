#pragma once

#include "sg/io/ReaderWriter.h"

namespace hes::image {

// The "image" plugin: JPEG, TIFF and EXR through OpenImageIO (PNG is the png plugin's), read
// into and written from sg::Image. Reads no scenes, so hes-conv falls back to it for image-to-image
// conversions.
class ImageReaderWriter : public sg::Inherit<sg::ReaderWriter, ImageReaderWriter> {
 public:
  std::vector<sg::FormatInfo> formats() const override;
  sg::ImageResult readImage(const std::filesystem::path& file,
                            const sg::Options& options) const override;
  sg::WriteResult writeImage(const sg::Image& image, const std::filesystem::path& file,
                             const sg::Options& options) const override;
};

}  // namespace hes::image
