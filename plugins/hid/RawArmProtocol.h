#pragma once

// The HES 3-DOF raw-HID protocol, version 1, of the WoodenHaptics kind: encoder counts in, motor
// currents out, report ID first, all multi-byte fields little-endian. Written for open-hardware
// arms (Teensy or similar raw-HID firmware); see /work/notes/hid-readme.md for the tables.
//
// Input report (device -> host), 16 bytes:
//   0      report ID 0x01
//   1      sequence number (uint8, +1 per report, wraps)
//   2..5   encoder A counts (int32)   base rotation
//   6..9   encoder B counts (int32)   proximal arm
//   10..13 encoder C counts (int32)   distal arm
//   14     buttons (bit per button)
//   15     status: bit0 amplifiers enabled, bit1 watchdog tripped, bit2 fault
// Output report (host -> device), 9 bytes:
//   0      report ID 0x02
//   1..2   motor A current (int16, mA)
//   3..4   motor B current (int16, mA)
//   5..6   motor C current (int16, mA)
//   7      control: bit0 enable amplifiers; bits 1..7 keep-alive counter, +1 per report. The
//          firmware zeroes its currents when the counter has not changed for a watchdog period.
//   8      watchdog period in ms (1..255; 0 = the firmware's own default)
//
// The original WoodenHaptics USB firmware sends three int16 counts and takes three int16 mA
// currents without sequence, status or keep-alive; this protocol widens the counts (a geared
// 2000-count encoder wraps int16 within a few turns) and adds what the servo loop's safety needs.

#include <array>
#include <cstddef>
#include <cstdint>

namespace hes::hid {

inline constexpr std::uint8_t kRawArmInputReportId = 0x01;
inline constexpr std::uint8_t kRawArmOutputReportId = 0x02;
inline constexpr std::size_t kRawArmInputSize = 16;
inline constexpr std::size_t kRawArmOutputSize = 9;

inline constexpr std::uint8_t kRawArmStatusEnabled = 0x01;
inline constexpr std::uint8_t kRawArmStatusWatchdogTripped = 0x02;
inline constexpr std::uint8_t kRawArmStatusFault = 0x04;

struct RawArmInput {
  std::uint8_t sequence = 0;
  std::array<std::int32_t, 3> counts{};
  std::uint8_t buttons = 0;
  std::uint8_t status = 0;
};

struct RawArmOutput {
  std::array<std::int16_t, 3> currentsMa{};
  bool enable = false;
  std::uint8_t keepAlive = 0;  // 7 bits used
  std::uint8_t watchdogMs = 0;
};

// False (and `input` untouched) for a report that is short or carries another ID. Longer
// reports are accepted: hidraw pads to the descriptor's size.
bool parseRawArmInput(const std::uint8_t* report, std::size_t length, RawArmInput& input);
void encodeRawArmInput(const RawArmInput& input, std::array<std::uint8_t, kRawArmInputSize>& out);

void encodeRawArmOutput(const RawArmOutput& output,
                        std::array<std::uint8_t, kRawArmOutputSize>& out);
bool parseRawArmOutput(const std::uint8_t* report, std::size_t length, RawArmOutput& output);

}  // namespace hes::hid
