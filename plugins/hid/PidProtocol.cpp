#include "PidProtocol.h"

#include <algorithm>
#include <cmath>

#include "LittleEndian.h"

namespace hes::hid {

PidDeviceControlReport encodePidDeviceControl(const PidLayout& layout, PidDeviceCommand command) {
  return {layout.deviceControlId, static_cast<std::uint8_t>(command)};
}

PidCreateNewEffectReport encodePidCreateNewEffect(const PidLayout& layout) {
  return {layout.createNewEffectId, layout.constantForceType, 0, 0};
}

PidSetEffectReport encodePidSetEffect(const PidLayout& layout, std::uint8_t block, int axis) {
  PidSetEffectReport r{};
  r[0] = layout.setEffectId;
  r[1] = block;
  r[2] = layout.constantForceType;
  writeU16(r.data() + 3, kPidInfiniteDuration);
  writeU16(r.data() + 5, 0);  // trigger repeat interval
  writeU16(r.data() + 7, 0);  // sample period: the device's default
  r[9] = 0xFF;                // gain: full
  r[10] = 0xFF;               // no trigger button
  r[11] = static_cast<std::uint8_t>(axis == 0 ? 0x01 : 0x02);
  r[12] = static_cast<std::uint8_t>(axis == 0 ? 0x40 : 0x80);  // 90 deg, 180 deg
  r[13] = 0;
  return r;
}

PidConstantForceReport encodePidConstantForce(const PidLayout& layout, std::uint8_t block,
                                              std::int16_t magnitude) {
  PidConstantForceReport r{};
  r[0] = layout.setConstantForceId;
  r[1] = block;
  writeI16(r.data() + 2, magnitude);
  return r;
}

PidEffectOperationReport encodePidEffectOperation(const PidLayout& layout, std::uint8_t block,
                                                  PidEffectOperation operation) {
  return {layout.effectOperationId, block, static_cast<std::uint8_t>(operation), 1};
}

std::int16_t pidMagnitude(const PidLayout& layout, double forceN) {
  if (!std::isfinite(forceN) || !(layout.fullScaleForceN > 0.0)) return 0;
  const double scaled = forceN / layout.fullScaleForceN * kPidMaxMagnitude;
  return static_cast<std::int16_t>(
      std::lround(std::clamp(scaled, -double(kPidMaxMagnitude), double(kPidMaxMagnitude))));
}

bool parsePidBlockLoad(const PidLayout& layout, const std::uint8_t* report, std::size_t length,
                       PidBlockLoad& load) {
  if (report == nullptr || length < 3 || report[0] != layout.blockLoadId) return false;
  load.block = report[1];
  load.status = report[2];
  load.ramPool = length >= kPidBlockLoadSize ? readU16(report + 3) : 0;
  return true;
}

bool parsePidJoystickInput(const PidLayout& layout, const std::uint8_t* report, std::size_t length,
                           PidJoystickInput& input) {
  const std::size_t needed =
      std::max({layout.inputXOffset + 2, layout.inputYOffset + 2, layout.inputButtonsOffset + 2});
  if (report == nullptr || length < needed || report[0] != layout.inputId) return false;
  const double scale = layout.inputLogicalMax > 0.0 ? layout.inputLogicalMax : 1.0;
  input.x = std::clamp(readI16(report + layout.inputXOffset) / scale, -1.0, 1.0);
  input.y = std::clamp(readI16(report + layout.inputYOffset) / scale, -1.0, 1.0);
  input.buttons = readU16(report + layout.inputButtonsOffset);
  return true;
}

std::string describeBlockLoadStatus(std::uint8_t status) {
  switch (static_cast<PidBlockLoadStatus>(status)) {
    case PidBlockLoadStatus::Success:
      return "success";
    case PidBlockLoadStatus::Full:
      return "effect memory full";
    case PidBlockLoadStatus::Error:
      return "load error";
  }
  return "unknown status " + std::to_string(status);
}

}  // namespace hes::hid
