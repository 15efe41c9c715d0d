#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "HidTransport.h"
#include "PidProtocol.h"

namespace hes::hid {

enum class HidProtocol { RawArm, Pid };

// What HES knows to drive: a table of VID:PIDs, plus any device whose top-level usage page is
// PID (0x0F), driven with kCommonPidLayout.
struct SupportedDevice {
  HidProtocol protocol = HidProtocol::RawArm;
  std::string name;
  PidLayout pidLayout;  // for HidProtocol::Pid
};

// Placeholder VID:PID of the open-hardware 3-DOF arm: pid.codes' test range (0x1209:0x0001),
// which must not ship in products. A built arm gets its own PID and a row in the table.
inline constexpr std::uint16_t kRawArmVendorId = 0x1209;
inline constexpr std::uint16_t kRawArmProductId = 0x0001;
inline constexpr std::uint16_t kPidUsagePage = 0x000F;

std::optional<SupportedDevice> classifyHidDevice(const HidDeviceInfo& info);
std::string protocolName(HidProtocol protocol);

}  // namespace hes::hid
