#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "sg/io/Options.h"
#include "sg/io/ReadResult.h"

namespace hes::png {

// Decodes a PNG held in memory into an sg::Image as the image plugin (OpenImageIO) gives it:
// rows from the top, channels as stored (grey, grey+alpha, RGB, RGBA), 8 or 16 bits
// (UInt16 in native byte order); palettes become RGB, a tRNS chunk an alpha channel, 1, 2 and
// 4-bit grey 8-bit; alpha straight, no gamma applied. `name` names the file in diagnostics and
// becomes the image's fileName. Refuses images over "image.maxBytes" before allocating them.
// Errors give the byte offset and, where known, the chunk. Never throws.
sg::ImageResult readPng(std::string_view bytes, const std::string& name,
                        const sg::Options& options);

// Reads a file and decodes it with readPng(); a missing file is NotFound.
sg::ImageResult readPngFile(const std::filesystem::path& file, const sg::Options& options);

}  // namespace hes::png
