#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "sg/core/Object.h"

namespace sg::haptics {

// What a device can do, as its maker states it. Forces are newtons, lengths metres, in the
// device's own frame (x right, y up, z toward the user, origin at the workspace's centre).
struct DeviceSpec {
  std::string name;          // "WoodenHaptics", "sim", ...
  int degreesOfFreedom = 3;  // translational ones sensed and actuated
  double maxContinuousForceN = 3.0;
  double maxPeakForceN = 8.0;
  double maxStiffnessNPerM = 1000.0;  // the stiffest wall it renders stably at 1 kHz
  double maxDampingNsPerM = 5.0;
  glm::dvec3 workspaceHalfExtentM{0.05};  // a box around the origin
  bool hasWatchdog = false;               // the device zeroes its force if not refreshed
};

// One reading of the device.
struct DeviceState {
  glm::dvec3 positionM{0.0};
  glm::dvec3 velocityMPerS{0.0};  // the device's own estimate, or zero where it has none
  std::uint32_t buttons = 0;      // bit per button
  std::int64_t timestampNs = 0;   // steady clock (std::chrono::steady_clock) when it was read
  bool valid = false;             // false: no fresh data this tick
};

// A device found by enumeration, before it is opened.
struct DeviceInfo {
  std::string uri;          // what --haptic takes: "sim", "hid:1234:5678", "hid:1234:5678:SERIAL"
  std::string description;  // manufacturer and product strings, protocol
};

// A haptic device as the servo loop sees it. open() and close() run outside the loop; read(),
// write() and the status calls run on the servo thread once a tick and must not allocate, lock
// a mutex others hold for long, or block for more than ~100 us.
class HapticDevice : public Object {
 public:
  virtual DeviceSpec spec() const = 0;
  // Opens the device `uri` names (its scheme is this plugin's); false with `error` set.
  virtual bool open(const std::string& uri, std::string& error) = 0;
  virtual void close() = 0;
  // The newest state; state.valid false where nothing new came (or the device is gone).
  virtual DeviceState read() = 0;
  // Commands a force (device frame). Returns false once the device is lost (unplugged).
  virtual bool write(const glm::dvec3& forceN) = 0;
  virtual bool connected() const = 0;
  // Devices of this plugin's kind present now.
  virtual std::vector<DeviceInfo> enumerate() = 0;
  // Arms the device's own watchdog where it has one (spec().hasWatchdog); milliseconds.
  virtual void setWatchdog(int /*milliseconds*/) {}
};

}  // namespace sg::haptics
