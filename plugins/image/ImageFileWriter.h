#pragma once

#include <filesystem>

#include "sg/io/Options.h"
#include "sg/io/ReadResult.h"

namespace sg {
class Image;
}

namespace hes::image {

// Writes an sg::Image through OpenImageIO in the format its extension names (the Registry's
// temporary twin keeps the extension, so that still works). Pixels are converted where the format
// cannot hold them: JPEG takes 8 bits, PNG 8 or 16 (float goes to 16), EXR half or float (integer
// goes to half). Never throws; refuses an empty image.
sg::WriteResult writeImageFile(const sg::Image& image, const std::filesystem::path& file,
                               const sg::Options& options);

}  // namespace hes::image
