#include "HidUri.h"

#include <cstdio>

namespace hes::hid {

namespace {

bool parseHex16(std::string text, std::uint16_t& value) {
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X'))
    text = text.substr(2);
  if (text.empty() || text.size() > 4) return false;
  unsigned v = 0;
  for (char c : text) {
    unsigned digit;
    if (c >= '0' && c <= '9') {
      digit = static_cast<unsigned>(c - '0');
    } else if (c >= 'a' && c <= 'f') {
      digit = static_cast<unsigned>(c - 'a' + 10);
    } else if (c >= 'A' && c <= 'F') {
      digit = static_cast<unsigned>(c - 'A' + 10);
    } else {
      return false;
    }
    v = v * 16 + digit;
  }
  value = static_cast<std::uint16_t>(v);
  return true;
}

}  // namespace

bool parseHidUri(const std::string& uri, HidUri& parsed, std::string& error) {
  parsed = HidUri{};
  if (uri == "hid") return true;
  const std::string prefix = "hid:";
  if (uri.rfind(prefix, 0) != 0) {
    error = "not a hid device URI: '" + uri + "' (want hid[:VID:PID[:SERIAL]])";
    return false;
  }
  const std::string rest = uri.substr(prefix.size());
  const auto colon = rest.find(':');
  if (colon == std::string::npos) {
    error = "hid URI '" + uri + "' names a vendor ID but no product ID (want hid:VID:PID)";
    return false;
  }
  const auto colon2 = rest.find(':', colon + 1);
  const std::string vid = rest.substr(0, colon);
  const std::string pid =
      rest.substr(colon + 1, colon2 == std::string::npos ? std::string::npos : colon2 - colon - 1);
  if (!parseHex16(vid, parsed.vendorId) || !parseHex16(pid, parsed.productId)) {
    error = "hid URI '" + uri + "': VID and PID must be hexadecimal, 1 to 4 digits";
    return false;
  }
  if (colon2 != std::string::npos) parsed.serial = rest.substr(colon2 + 1);
  parsed.any = false;
  return true;
}

std::string formatVidPid(std::uint16_t vendorId, std::uint16_t productId) {
  char text[16];
  std::snprintf(text, sizeof text, "%04x:%04x", vendorId, productId);
  return text;
}

std::string formatHidUri(std::uint16_t vendorId, std::uint16_t productId,
                         const std::string& serial) {
  std::string uri = "hid:" + formatVidPid(vendorId, productId);
  if (!serial.empty()) uri += ":" + serial;
  return uri;
}

}  // namespace hes::hid
