#pragma once

#include <glm/glm.hpp>
#include <string>

#include "HidTransport.h"
#include "sg/haptics/HapticDevice.h"

namespace hes::hid {

// One HID haptic protocol over an open transport. read() and write() run on the servo thread:
// no allocation, no blocking; they return false on a transport error (the device is gone).
class ProtocolDriver {
 public:
  // At most this many queued input reports are drained per read, bounding its time.
  static constexpr int kMaxReportsPerRead = 64;

  virtual ~ProtocolDriver() = default;
  virtual sg::haptics::DeviceSpec spec() const = 0;
  virtual bool start(HidTransport& transport, std::string& error) = 0;
  virtual void stop(HidTransport& transport) = 0;
  // Sets state.valid (and the rest) when a new report came; leaves it false otherwise.
  virtual bool read(HidTransport& transport, sg::haptics::DeviceState& state) = 0;
  virtual bool write(HidTransport& transport, const glm::dvec3& forceN) = 0;
  virtual void setWatchdog(int /*milliseconds*/) {}
};

}  // namespace hes::hid
