#pragma once

#include <cstdint>

namespace hes::hid {

inline std::uint16_t readU16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::int16_t readI16(const std::uint8_t* p) {
  return static_cast<std::int16_t>(readU16(p));
}
inline std::int32_t readI32(const std::uint8_t* p) {
  const std::uint32_t v =
      static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
      (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
  return static_cast<std::int32_t>(v);
}
inline void writeU16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xffu);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void writeI16(std::uint8_t* p, std::int16_t v) {
  writeU16(p, static_cast<std::uint16_t>(v));
}
inline void writeI32(std::uint8_t* p, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i)
    p[i] = static_cast<std::uint8_t>((u >> (8 * i)) & 0xffu);
}

}  // namespace hes::hid
