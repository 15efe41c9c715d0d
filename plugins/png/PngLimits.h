#pragma once

#include <cstdint>
#include <limits>

#include "sg/io/Options.h"

namespace hes::png {

// The default cap on the pixel bytes of one image, the image plugin's: 256 MiB, an 8192 x 8192
// RGBA 8-bit texture. "image.maxBytes" overrides it for both plugins.
constexpr std::uint64_t kDefaultMaxImageBytes = std::uint64_t(1) << 28;

// Files larger than this are not read into memory at all.
constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 31;

inline std::uint64_t maxImageBytes(const sg::Options& options) {
  const double v = options.getDouble("image.maxBytes", double(kDefaultMaxImageBytes));
  if (!(v > 0.0)) return kDefaultMaxImageBytes;
  if (v >= 1.8e19) return std::numeric_limits<std::uint64_t>::max();
  return std::uint64_t(v);
}

}  // namespace hes::png
