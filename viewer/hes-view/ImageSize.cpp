#include "ImageSize.h"

#include <charconv>

namespace hes {

std::optional<ImageSize> ImageSize::parse(const std::string& text) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos) return {};
  ImageSize size;
  const char* begin = text.data();
  const char* end = begin + text.size();
  auto w = std::from_chars(begin, begin + x, size.width);
  auto h = std::from_chars(begin + x + 1, end, size.height);
  if (w.ec != std::errc() || w.ptr != begin + x || h.ec != std::errc() || h.ptr != end) return {};
  if (size.width < 1 || size.height < 1 || size.width > 16384 || size.height > 16384) return {};
  return size;
}

}  // namespace hes
