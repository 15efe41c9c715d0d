#include "CircleDevice.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <numbers>

#include "sg/io/Plugin.h"

namespace hesexample {

namespace {

std::int64_t steadyNs() {
  // The servo loop and its telemetry use the steady clock too.
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// A whole-string number, so "circle:2x:1" is refused rather than read as 2.
bool parseNumber(const std::string& text, double& out) {
  try {
    std::size_t used = 0;
    out = std::stod(text, &used);
    return used == text.size() && std::isfinite(out);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

sg::haptics::DeviceSpec CircleDevice::spec() const {
  sg::haptics::DeviceSpec spec;
  spec.name = "circle";
  spec.degreesOfFreedom = 3;
  spec.maxContinuousForceN = 3.0;
  spec.maxPeakForceN = 8.0;
  spec.maxStiffnessNPerM = 1000.0;
  spec.workspaceHalfExtentM = glm::dvec3(0.1);
  return spec;
}

bool CircleDevice::open(const std::string& uri, std::string& error) {
  // The registry picked this plugin by the URI's scheme; the rest is this device's business.
  double radiusMm = 20.0;
  double periodS = 2.0;
  if (uri != "circle") {
    const std::string prefix = "circle:";
    const std::size_t colon = uri.find(':', prefix.size());
    if (uri.rfind(prefix, 0) != 0 || colon == std::string::npos ||
        !parseNumber(uri.substr(prefix.size(), colon - prefix.size()), radiusMm) ||
        !parseNumber(uri.substr(colon + 1), periodS)) {
      error = "expected circle or circle:RADIUS_MM:PERIOD_S, not '" + uri + "'";
      return false;
    }
  }
  if (!(radiusMm > 0.0 && radiusMm <= 100.0) || !(periodS >= 0.1 && periodS <= 3600.0)) {
    error = "radius must be in (0, 100] mm and period in [0.1, 3600] s: '" + uri + "'";
    return false;
  }
  radiusM_ = radiusMm * 1e-3;
  periodS_ = periodS;
  startNs_ = steadyNs();
  open_.store(true, std::memory_order_release);
  return true;
}

void CircleDevice::close() {
  open_.store(false, std::memory_order_release);
}

sg::haptics::DeviceState CircleDevice::read() {
  sg::haptics::DeviceState state;
  if (!connected()) return state;  // valid stays false: the loop holds the last force at zero
  state.timestampNs = steadyNs();
  const double omega = 2.0 * std::numbers::pi / periodS_;
  const double angle = omega * double(state.timestampNs - startNs_) * 1e-9;
  state.positionM = {radiusM_ * std::cos(angle), radiusM_ * std::sin(angle), 0.0};
  state.velocityMPerS = {-radiusM_ * omega * std::sin(angle), radiusM_ * omega * std::cos(angle),
                         0.0};
  state.valid = true;
  return state;
}

bool CircleDevice::write(const glm::dvec3&) {
  // A real device sends the force here (within spec().maxPeakForceN; the loop has clamped it).
  // Returning false tells the loop the device is gone, as an unplugged one would.
  return connected();
}

std::vector<sg::haptics::DeviceInfo> CircleDevice::enumerate() {
  // A hardware plugin lists what is plugged in now; this one is always there.
  return {{"circle",
           "example device plugin: the tip goes round a circle (circle:RADIUS_MM:PERIOD_S, "
           "default 20 mm in 2 s)"}};
}

}  // namespace hesexample

// Kind, plugin name, the URI scheme it opens ("circle" in "circle:30:4"), a description, the
// class. The registry makes one object per device it opens.
HES_PLUGIN(HES_PLUGIN_DEVICE, "circle", "circle", "example haptic device: a tip on a circle",
           hesexample::CircleDevice)
