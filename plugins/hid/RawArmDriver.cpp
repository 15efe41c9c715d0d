#include "RawArmDriver.h"

#include <algorithm>

namespace hes::hid {

sg::haptics::DeviceSpec RawArmDriver::spec() const {
  sg::haptics::DeviceSpec spec;
  spec.name = "WoodenHaptics-kind 3-DOF arm (raw HID)";
  spec.degreesOfFreedom = 3;
  // WoodenHaptics' published limits.
  spec.maxContinuousForceN = 5.0;
  spec.maxPeakForceN = 8.0;
  spec.maxStiffnessNPerM = 1000.0;
  spec.maxDampingNsPerM = 8.0;
  spec.workspaceHalfExtentM = glm::dvec3(geometry_.workspaceRadiusM);
  spec.hasWatchdog = true;
  return spec;
}

bool RawArmDriver::start(HidTransport& transport, std::string& error) {
  haveCounts_ = false;
  // Arms the watchdog period with the amplifiers still off.
  if (!send(transport, {0, 0, 0}, false)) {
    error = "the first output report failed: " + transport.lastError();
    return false;
  }
  return true;
}

void RawArmDriver::stop(HidTransport& transport) {
  (void)send(transport, {0, 0, 0}, false);
}

bool RawArmDriver::read(HidTransport& transport, sg::haptics::DeviceState& state) {
  bool fresh = false;
  for (int i = 0; i < kMaxReportsPerRead; ++i) {
    const int n = transport.read(inBuffer_.data(), inBuffer_.size(), 0);
    if (n < 0) return false;
    if (n == 0) break;
    // Stale reports are drained; only the newest well-formed one counts.
    if (parseRawArmInput(inBuffer_.data(), static_cast<std::size_t>(n), lastInput_)) fresh = true;
  }
  if (!fresh) return true;
  for (int i = 0; i < 3; ++i)
    counts_[i] = lastInput_.counts[i];
  haveCounts_ = true;
  state.positionM = forwardKinematics(geometry_, counts_);
  state.velocityMPerS = glm::dvec3(0.0);
  state.buttons = lastInput_.buttons;
  state.valid = (lastInput_.status & kRawArmStatusFault) == 0;
  return true;
}

bool RawArmDriver::write(HidTransport& transport, const glm::dvec3& forceN) {
  // Without a pose there is no Jacobian: keep the amplifiers off.
  if (!haveCounts_) return send(transport, {0, 0, 0}, false);
  return send(transport, motorCurrentsMa(geometry_, counts_, forceN), true);
}

void RawArmDriver::setWatchdog(int milliseconds) {
  watchdogMs_ = static_cast<std::uint8_t>(std::clamp(milliseconds, 1, 255));
}

bool RawArmDriver::send(HidTransport& transport, const std::array<std::int16_t, 3>& currents,
                        bool enable) {
  RawArmOutput output;
  output.currentsMa = currents;
  output.enable = enable;
  output.keepAlive = keepAlive_;
  output.watchdogMs = watchdogMs_;
  keepAlive_ = static_cast<std::uint8_t>((keepAlive_ + 1) & 0x7f);
  encodeRawArmOutput(output, outBuffer_);
  return transport.write(outBuffer_.data(), outBuffer_.size()) >= 0;
}

}  // namespace hes::hid
