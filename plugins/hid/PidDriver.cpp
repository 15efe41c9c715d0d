#include "PidDriver.h"

#include <algorithm>

namespace hes::hid {

sg::haptics::DeviceSpec PidDriver::spec() const {
  sg::haptics::DeviceSpec spec;
  spec.name = "HID PID constant-force device";
  spec.degreesOfFreedom = std::clamp(layout_.axes, 1, 2);
  spec.maxContinuousForceN = layout_.fullScaleForceN;
  spec.maxPeakForceN = layout_.fullScaleForceN;
  // Joystick motors behind a USB full-speed link render soft walls only.
  spec.maxStiffnessNPerM = 200.0;
  spec.maxDampingNsPerM = 1.0;
  spec.workspaceHalfExtentM = {layout_.workspaceHalfExtentM, layout_.workspaceHalfExtentM, 0.0};
  spec.hasWatchdog = false;
  return spec;
}

bool PidDriver::createEffect(HidTransport& transport, int axis, std::string& error) {
  const auto create = encodePidCreateNewEffect(layout_);
  if (transport.sendFeature(create.data(), create.size()) < 0) {
    error = "PID Create New Effect (feature report " + std::to_string(layout_.createNewEffectId) +
            ") failed: " + transport.lastError();
    return false;
  }
  std::array<std::uint8_t, 64> answer{};
  answer[0] = layout_.blockLoadId;
  const int n = transport.getFeature(answer.data(), answer.size());
  PidBlockLoad load;
  if (n < 0 || !parsePidBlockLoad(layout_, answer.data(), static_cast<std::size_t>(n), load)) {
    error = "PID Block Load (feature report " + std::to_string(layout_.blockLoadId) +
            ") gave no answer: " + (n < 0 ? transport.lastError() : "malformed report");
    return false;
  }
  if (load.status != static_cast<std::uint8_t>(PidBlockLoadStatus::Success) || load.block == 0) {
    error = "PID Block Load refused the constant-force effect: " +
            describeBlockLoadStatus(load.status) + " (block " + std::to_string(load.block) + ")";
    return false;
  }
  blocks_[axis] = load.block;
  if (!sendOutput(transport, encodePidSetEffect(layout_, load.block, axis)) ||
      !sendOutput(transport, encodePidConstantForce(layout_, load.block, 0)) ||
      !sendOutput(transport,
                  encodePidEffectOperation(layout_, load.block, PidEffectOperation::Start))) {
    error = "PID effect set-up failed: " + transport.lastError();
    return false;
  }
  ++effects_;
  return true;
}

bool PidDriver::start(HidTransport& transport, std::string& error) {
  effects_ = 0;
  blocks_ = {};
  // Reset clears effects a previous program left behind; then the motors are enabled.
  if (!sendOutput(transport, encodePidDeviceControl(layout_, PidDeviceCommand::Reset)) ||
      !sendOutput(transport, encodePidDeviceControl(layout_, PidDeviceCommand::EnableActuators))) {
    error = "PID Device Control failed: " + transport.lastError();
    return false;
  }
  const int axes = std::clamp(layout_.axes, 1, 2);
  for (int axis = 0; axis < axes; ++axis) {
    if (!createEffect(transport, axis, error)) {
      stop(transport);
      return false;
    }
  }
  return true;
}

void PidDriver::stop(HidTransport& transport) {
  for (int axis = 0; axis < effects_; ++axis) {
    (void)sendOutput(transport,
                     encodePidEffectOperation(layout_, blocks_[axis], PidEffectOperation::Stop));
  }
  effects_ = 0;
  (void)sendOutput(transport, encodePidDeviceControl(layout_, PidDeviceCommand::DisableActuators));
}

bool PidDriver::read(HidTransport& transport, sg::haptics::DeviceState& state) {
  bool fresh = false;
  PidJoystickInput input;
  for (int i = 0; i < kMaxReportsPerRead; ++i) {
    const int n = transport.read(inBuffer_.data(), inBuffer_.size(), 0);
    if (n < 0) return false;
    if (n == 0) break;
    // Other input reports (PID State, ...) are skipped.
    if (parsePidJoystickInput(layout_, inBuffer_.data(), static_cast<std::size_t>(n), input)) {
      fresh = true;
    }
  }
  if (!fresh) return true;
  const double extent = layout_.workspaceHalfExtentM;
  state.positionM = {input.x * extent, -input.y * extent, 0.0};
  state.velocityMPerS = glm::dvec3(0.0);
  state.buttons = input.buttons;
  state.valid = true;
  return true;
}

bool PidDriver::write(HidTransport& transport, const glm::dvec3& forceN) {
  // HID +Y points toward the user (stick pulled back), the device's +y up: hence the minus.
  const double along[2] = {forceN.x, -forceN.y};
  for (int axis = 0; axis < effects_; ++axis) {
    const std::int16_t magnitude = pidMagnitude(layout_, along[axis]);
    if (!sendOutput(transport, encodePidConstantForce(layout_, blocks_[axis], magnitude))) {
      return false;
    }
  }
  return true;
}

}  // namespace hes::hid
