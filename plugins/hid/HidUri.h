#pragma once

#include <cstdint>
#include <string>

namespace hes::hid {

// "hid", "hid:VID:PID" or "hid:VID:PID:SERIAL", VID and PID in hex (1-4 digits, "0x" allowed).
struct HidUri {
  bool any = true;  // plain "hid": the first supported device
  std::uint16_t vendorId = 0;
  std::uint16_t productId = 0;
  std::string serial;
};

bool parseHidUri(const std::string& uri, HidUri& parsed, std::string& error);
std::string formatHidUri(std::uint16_t vendorId, std::uint16_t productId,
                         const std::string& serial);
std::string formatVidPid(std::uint16_t vendorId, std::uint16_t productId);

}  // namespace hes::hid
