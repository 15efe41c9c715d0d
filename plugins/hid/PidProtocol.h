#pragma once

// USB HID PID (Physical Interface Device, usage page 0x0F) constant-force effects, as force-
// feedback joysticks take them. Report IDs and field positions differ per device and are really
// declared in each device's report descriptor; instead of parsing it, a PidLayout names them.
// kCommonPidLayout is the layout of the widely copied force-feedback joystick descriptor (the
// one of the Microsoft SideWinder Force Feedback 2 that many open firmwares reuse). All fields
// little-endian; byte 0 is the report ID.
//
//   Set Effect (output)        id, block, effect type, duration u16 (0xFFFF = infinite),
//                              trigger repeat u16, sample period u16, gain u8, trigger button
//                              u8 (0xFF none), axes enable u8 (bit0 X, bit1 Y, bit2 direction),
//                              direction X u8, direction Y u8 (polar, 0..255 = 0..360 deg)
//   Set Constant Force (out)   id, block, magnitude i16 (-10000..10000)
//   Effect Operation (out)     id, block, operation u8 (1 start, 2 start solo, 3 stop),
//                              loop count u8
//   Device Control (out)       id, command u8 (1 enable actuators, 2 disable actuators,
//                              3 stop all effects, 4 reset, 5 pause, 6 continue)
//   Create New Effect (feat.)  id, effect type u8 (1 constant force), byte count u16
//   PID Block Load (feature)   id, block u8 (1-based), status u8 (1 success, 2 full,
//                              3 error), RAM pool available u16
//   Joystick input (input)     id, X i16, Y i16, buttons u16 (logical -32767..32767)

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace hes::hid {

struct PidLayout {
  std::uint8_t setEffectId = 0x01;
  std::uint8_t setConstantForceId = 0x05;
  std::uint8_t effectOperationId = 0x0A;
  std::uint8_t deviceControlId = 0x0C;
  std::uint8_t createNewEffectId = 0x05;  // feature reports have their own ID space
  std::uint8_t blockLoadId = 0x06;
  std::uint8_t constantForceType = 0x01;
  std::uint8_t inputId = 0x01;
  std::size_t inputXOffset = 1;
  std::size_t inputYOffset = 3;
  std::size_t inputButtonsOffset = 5;
  double inputLogicalMax = 32767.0;
  int axes = 2;                        // actuated axes, 1 or 2
  double fullScaleForceN = 1.0;        // the force a magnitude of 10000 gives (an assumption)
  double workspaceHalfExtentM = 0.05;  // what full stick deflection stands for
};

inline constexpr PidLayout kCommonPidLayout{};

inline constexpr std::size_t kPidSetEffectSize = 14;
inline constexpr std::size_t kPidSetConstantForceSize = 4;
inline constexpr std::size_t kPidEffectOperationSize = 4;
inline constexpr std::size_t kPidDeviceControlSize = 2;
inline constexpr std::size_t kPidCreateNewEffectSize = 4;
inline constexpr std::size_t kPidBlockLoadSize = 5;
inline constexpr std::size_t kPidInputSize = 7;  // for the common layout

inline constexpr std::uint16_t kPidInfiniteDuration = 0xFFFF;
inline constexpr std::int16_t kPidMaxMagnitude = 10000;

enum class PidDeviceCommand : std::uint8_t {
  EnableActuators = 1,
  DisableActuators = 2,
  StopAllEffects = 3,
  Reset = 4,
  Pause = 5,
  Continue = 6,
};
enum class PidEffectOperation : std::uint8_t { Start = 1, StartSolo = 2, Stop = 3 };
enum class PidBlockLoadStatus : std::uint8_t { Success = 1, Full = 2, Error = 3 };

struct PidBlockLoad {
  std::uint8_t block = 0;
  std::uint8_t status = 0;
  std::uint16_t ramPool = 0;
};

struct PidJoystickInput {
  double x = 0.0;  // -1..1, HID direction (+X right, +Y toward the user)
  double y = 0.0;
  std::uint16_t buttons = 0;
};

using PidDeviceControlReport = std::array<std::uint8_t, kPidDeviceControlSize>;
using PidCreateNewEffectReport = std::array<std::uint8_t, kPidCreateNewEffectSize>;
using PidSetEffectReport = std::array<std::uint8_t, kPidSetEffectSize>;
using PidConstantForceReport = std::array<std::uint8_t, kPidSetConstantForceSize>;
using PidEffectOperationReport = std::array<std::uint8_t, kPidEffectOperationSize>;

PidDeviceControlReport encodePidDeviceControl(const PidLayout& layout, PidDeviceCommand command);
PidCreateNewEffectReport encodePidCreateNewEffect(const PidLayout& layout);
// An infinite constant-force effect acting on `axis` (0 X, 1 Y) alone, so that the sign of its
// magnitude gives the direction along that axis: polar direction 90 deg (east, +X) for X and
// 180 deg (south, +Y) for Y.
PidSetEffectReport encodePidSetEffect(const PidLayout& layout, std::uint8_t block, int axis);
PidConstantForceReport encodePidConstantForce(const PidLayout& layout, std::uint8_t block,
                                              std::int16_t magnitude);
PidEffectOperationReport encodePidEffectOperation(const PidLayout& layout, std::uint8_t block,
                                                  PidEffectOperation operation);

// Magnitude for a force along one axis: F / fullScale * 10000, rounded and clamped; NaN -> 0.
std::int16_t pidMagnitude(const PidLayout& layout, double forceN);

bool parsePidBlockLoad(const PidLayout& layout, const std::uint8_t* report, std::size_t length,
                       PidBlockLoad& load);
// False (and `input` untouched) for a short report or another ID.
bool parsePidJoystickInput(const PidLayout& layout, const std::uint8_t* report, std::size_t length,
                           PidJoystickInput& input);

std::string describeBlockLoadStatus(std::uint8_t status);

}  // namespace hes::hid
