#pragma once

#include <filesystem>
#include <string>
#include <variant>

#include "sg/io/Diagnostic.h"
#include "sg/io/Options.h"
#include "sg/io/ReadResult.h"

namespace sg {
class Image;
}

namespace hes::png {

// The writer's defaults (options "png.compressionLevel", 0-9, and "png.filter", none, sub, up,
// average, paeth or all). Measured on the pipeline's two 1024 x 1774 RGB textures: zlib level 2
// with the Average filter writes them about as small as level 3 with Sub and a fifth smaller than
// level 1 with none, in two thirds of level 3's time (levels 4 and 6 take 1.5 and 4 times as
// long for 5-10 % less); and it decodes them twice as fast as libpng's adaptive choice among all
// five filters, which favours Paeth, the slowest to undo.
constexpr int kDefaultCompressionLevel = 2;
constexpr const char* kDefaultFilter = "average";

// Encodes an sg::Image of 1 to 4 channels (grey, grey+alpha, RGB, RGBA) as PNG: UInt8 as 8 bits,
// UInt16 as 16, Float32 clamped to [0, 1] as 16 (as the image plugin writes it). Rows from the
// top, alpha straight. `name` names the file in diagnostics. Never throws.
std::variant<std::string, sg::Diagnostic> encodePng(const sg::Image& image, const std::string& name,
                                                    const sg::Options& options);

// Writes encodePng()'s bytes to `file`; on failure nothing is left at `file`.
sg::WriteResult writePngFile(const sg::Image& image, const std::filesystem::path& file,
                             const sg::Options& options);

}  // namespace hes::png
