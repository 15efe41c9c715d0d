#include "HidDeviceTable.h"

namespace hes::hid {

namespace {

struct KnownDevice {
  std::uint16_t vendorId;
  std::uint16_t productId;
  HidProtocol protocol;
  const char* name;
};

// PID joysticks below use kCommonPidLayout; their own descriptors were not checked on hardware.
constexpr KnownDevice kKnownDevices[] = {
    {kRawArmVendorId, kRawArmProductId, HidProtocol::RawArm,
     "3-DOF raw-HID arm (WoodenHaptics kind; placeholder pid.codes test VID:PID)"},
    {0x045E, 0x001B, HidProtocol::Pid, "Microsoft SideWinder Force Feedback 2"},
};

}  // namespace

std::optional<SupportedDevice> classifyHidDevice(const HidDeviceInfo& info) {
  for (const KnownDevice& known : kKnownDevices) {
    if (known.vendorId == info.vendorId && known.productId == info.productId) {
      return SupportedDevice{known.protocol, known.name, kCommonPidLayout};
    }
  }
  if (info.usagePage == kPidUsagePage) {
    return SupportedDevice{HidProtocol::Pid, "HID PID force-feedback device", kCommonPidLayout};
  }
  return std::nullopt;
}

std::string protocolName(HidProtocol protocol) {
  return protocol == HidProtocol::RawArm ? "raw-HID 3-DOF arm protocol" : "HID PID constant force";
}

}  // namespace hes::hid
