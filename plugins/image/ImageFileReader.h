#pragma once

#include <cstdint>
#include <filesystem>

#include "sg/io/Options.h"
#include "sg/io/ReadResult.h"

namespace hes::image {

// The default cap on the pixel bytes of one image ("image.maxBytes" overrides it): 256 MiB, an
// 8192 x 8192 RGBA 8-bit texture. A header claiming more is refused before anything is allocated.
constexpr std::uint64_t kDefaultMaxImageBytes = std::uint64_t(1) << 28;

// Reads the first subimage of a file through OpenImageIO into an sg::Image: 8-bit and 16-bit
// unsigned data as stored, everything else (half, float, double, signed or wider integers) as
// Float32; channels as stored, rows from the top. Never throws; errors name the file.
sg::ImageResult readImageFile(const std::filesystem::path& file, const sg::Options& options);

}  // namespace hes::image
