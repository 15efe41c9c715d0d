#include "interact/Keys.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace hes::interact {

int modifierBitOfKey(int keyCode) {
  switch (keyCode) {
    case key::LeftShift:
    case key::RightShift:
      return mod::Shift;
    case key::LeftControl:
    case key::RightControl:
      return mod::Control;
    case key::LeftAlt:
    case key::RightAlt:
      return mod::Alt;
    case key::LeftSuper:
    case key::RightSuper:
      return mod::Super;
    default:
      return 0;
  }
}

NamedKey keyFromName(std::string_view name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  NamedKey result;
  result.name = lower;
  const auto one = [&](int code) {
    result.codes = {code};
    return result;
  };
  const auto modifier = [&](std::string canonical, int left, int right, int bit) {
    result.name = std::move(canonical);
    result.codes = {left, right};
    result.modifierBit = bit;
    return result;
  };
  if (lower.size() == 1) {
    const char c = lower[0];
    if (c >= 'a' && c <= 'z') return one(key::A + (c - 'a'));
    if (c >= '0' && c <= '9') return one(key::D0 + (c - '0'));
    return result;
  }
  if (lower.size() <= 3 && lower[0] == 'f' &&
      std::all_of(lower.begin() + 1, lower.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const int n = std::stoi(lower.substr(1));
    if (n >= 1 && n <= 12 && lower[1] != '0') return one(key::F1 + n - 1);
    return result;
  }
  if (lower == "ctrl" || lower == "control")
    return modifier("ctrl", key::LeftControl, key::RightControl, mod::Control);
  if (lower == "alt") return modifier("alt", key::LeftAlt, key::RightAlt, mod::Alt);
  if (lower == "shift") return modifier("shift", key::LeftShift, key::RightShift, mod::Shift);
  if (lower == "super") return modifier("super", key::LeftSuper, key::RightSuper, mod::Super);
  static const std::pair<const char*, int> named[] = {
      {"escape", key::Escape},       {"esc", key::Escape},
      {"space", key::Space},         {"enter", key::Enter},
      {"return", key::Enter},        {"tab", key::Tab},
      {"backspace", key::Backspace}, {"left", key::Left},
      {"right", key::Right},         {"up", key::Up},
      {"down", key::Down},
  };
  for (const auto& [text, code] : named) {
    if (lower == text) {
      if (code == key::Escape) result.name = "escape";
      if (code == key::Enter) result.name = "enter";
      return one(code);
    }
  }
  return result;
}

}  // namespace hes::interact
