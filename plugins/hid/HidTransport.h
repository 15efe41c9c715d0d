#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hes::hid {

// A HID device as enumeration sees it, before it is opened.
struct HidDeviceInfo {
  std::uint16_t vendorId = 0;
  std::uint16_t productId = 0;
  std::string serial;
  std::string manufacturer;
  std::string product;
  std::uint16_t usagePage = 0;  // of the top-level collection
  std::uint16_t usage = 0;
  std::string path;  // platform path (hidraw node), informational
};

// The seam between the haptic protocols and the operating system's HID stack. One transport
// holds at most one open device. Reports always carry their report ID in byte 0 (0 where the
// device uses none). Return values follow hidapi: a byte count, 0 for "nothing", -1 for an
// error; once a call returns -1 the device counts as gone (unplugged) and stays gone.
class HidTransport {
 public:
  virtual ~HidTransport() = default;
  virtual std::vector<HidDeviceInfo> enumerate() = 0;
  // Opens VID:PID (and the serial, when not empty); false with `error` set.
  virtual bool open(std::uint16_t vendorId, std::uint16_t productId, const std::string& serial,
                    std::string& error) = 0;
  virtual void close() = 0;
  virtual bool isOpen() const = 0;
  // One input report into `buffer`, waiting at most `timeoutMs` (0 polls, never blocks).
  virtual int read(std::uint8_t* buffer, std::size_t capacity, int timeoutMs) = 0;
  virtual int write(const std::uint8_t* report, std::size_t length) = 0;
  virtual int sendFeature(const std::uint8_t* report, std::size_t length) = 0;
  // `buffer[0]` names the report ID asked for; the answer replaces it, ID first.
  virtual int getFeature(std::uint8_t* buffer, std::size_t capacity) = 0;
  // Why the last call failed, for messages outside the servo loop.
  virtual std::string lastError() const = 0;
};

}  // namespace hes::hid
