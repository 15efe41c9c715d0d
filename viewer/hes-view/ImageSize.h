#pragma once

#include <optional>
#include <string>

namespace hes {

struct ImageSize {
  int width = 0;
  int height = 0;

  // "1280x720" (an 'X' too); nothing for anything else or a side outside 1..16384.
  static std::optional<ImageSize> parse(const std::string& text);
};

}  // namespace hes
