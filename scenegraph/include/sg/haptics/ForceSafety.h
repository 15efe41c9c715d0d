#pragma once

#include <cstdint>
#include <glm/glm.hpp>

#include "sg/haptics/HapticDevice.h"

namespace sg::haptics {

// Why the force sent differs from the force computed (the most serious reason of a tick).
enum class SafetyReason : std::uint8_t {
  None = 0,
  Ramp,         // scaled down during the ramp-in after start
  SlewLimited,  // changed faster than the slew limit allows
  Clamped,      // above min(device continuous maximum, application cap)
  Overrun,      // the tick came too late after the previous one: zero
  Stale,        // the device state is older than the limit (or never came): zero
  NotFinite,    // NaN or infinity in the state or the force: zero
  DeviceLost,   // write() failed or the device is no longer connected: zero from then on
};
const char* safetyReasonName(SafetyReason reason);

struct SafetyLimits {
  double applicationMaxForceN = 3.0;
  double slewRateNPerS = 200.0;
  double rampSeconds = 0.5;
  std::int64_t staleAfterNs = 5'000'000;
  std::int64_t overrunAfterNs = 3'000'000;  // three periods at 1 kHz
};

struct SafetyInput {
  glm::dvec3 forceN{0.0};
  std::int64_t nowNs = 0;
  std::int64_t stateTimestampNs = 0;
  bool stateEverValid = false;
  bool inputsFinite = true;  // the state (and anything else the force came from)
  bool connected = true;
};

struct SafetyOutput {
  glm::dvec3 forceN{0.0};
  SafetyReason reason = SafetyReason::None;
};

// The last stage before the device: a zero on anything suspicious, otherwise a ramp-in, a
// magnitude clamp and a slew limit. After a zero the force comes back at the slew rate. A lost
// device stays lost until start() is called again.
class ForceSafety {
 public:
  ForceSafety(const DeviceSpec& spec, const SafetyLimits& limits);

  void start(std::int64_t nowNs);
  SafetyOutput apply(const SafetyInput& input);
  // Called when write() fails: zero from now on.
  void markDeviceLost() { lost_ = true; }
  bool deviceLost() const { return lost_; }
  double maxForceN() const { return maxForce_; }
  const SafetyLimits& limits() const { return limits_; }

 private:
  SafetyOutput zero(SafetyReason reason, std::int64_t nowNs);

  SafetyLimits limits_;
  double maxForce_;
  std::int64_t startNs_ = 0;
  std::int64_t lastNs_ = 0;
  bool started_ = false;
  bool lost_ = false;
  glm::dvec3 last_{0.0};
};

}  // namespace sg::haptics
