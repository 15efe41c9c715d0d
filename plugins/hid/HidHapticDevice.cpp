#include "HidHapticDevice.h"

#include <chrono>
#include <cmath>

#include "HidUri.h"
#include "HidapiTransport.h"
#include "PidDriver.h"
#include "RawArmDriver.h"
#include "sg/io/Plugin.h"

namespace hes::hid {

HidHapticDevice::HidHapticDevice() : HidHapticDevice(std::make_unique<HidapiTransport>()) {}

HidHapticDevice::HidHapticDevice(std::unique_ptr<HidTransport> transport)
    : transport_(std::move(transport)) {}

HidHapticDevice::~HidHapticDevice() {
  close();
}

sg::haptics::DeviceSpec HidHapticDevice::spec() const {
  if (driver_ != nullptr) return driver_->spec();
  // Before open(): the arm's, the most capable device this plugin drives.
  return RawArmDriver().spec();
}

bool HidHapticDevice::open(const std::string& uri, std::string& error) {
  try {
    close();
    HidUri wanted;
    if (!parseHidUri(uri, wanted, error)) return false;
    const std::vector<HidDeviceInfo> present = transport_->enumerate();
    const HidDeviceInfo* chosen = nullptr;
    std::optional<SupportedDevice> support;
    for (const HidDeviceInfo& info : present) {
      if (!wanted.any && (info.vendorId != wanted.vendorId || info.productId != wanted.productId ||
                          (!wanted.serial.empty() && info.serial != wanted.serial))) {
        continue;
      }
      support = classifyHidDevice(info);
      if (support) {
        chosen = &info;
        break;
      }
      if (!wanted.any) {
        error = "hid: " + formatVidPid(info.vendorId, info.productId) + " (" + info.manufacturer +
                " " + info.product + ") is neither a raw-HID arm in HES's table nor a HID PID " +
                "device (usage page 0x0F)";
        return false;
      }
    }
    if (chosen == nullptr) {
      if (wanted.any) {
        error = "hid: no supported HID haptic device present (" + std::to_string(present.size()) +
                " HID devices seen; raw-HID arms by VID:PID, PID force-feedback devices by usage "
                "page 0x0F; is the hidraw node readable?)";
      } else {
        error = "hid: no device " + formatHidUri(wanted.vendorId, wanted.productId, wanted.serial) +
                " present";
      }
      return false;
    }
    std::string why;
    if (!transport_->open(chosen->vendorId, chosen->productId, chosen->serial, why)) {
      error = "hid: cannot open " +
              formatHidUri(chosen->vendorId, chosen->productId, chosen->serial) + ": " + why;
      return false;
    }
    protocol_ = support->protocol;
    if (protocol_ == HidProtocol::RawArm) {
      driver_ = std::make_unique<RawArmDriver>();
    } else {
      driver_ = std::make_unique<PidDriver>(support->pidLayout);
    }
    if (watchdogMs_ > 0) driver_->setWatchdog(watchdogMs_);
    if (!driver_->start(*transport_, why)) {
      error = "hid: " + support->name + " " + formatVidPid(chosen->vendorId, chosen->productId) +
              ": " + why;
      driver_.reset();
      transport_->close();
      return false;
    }
    connected_ = true;
    return true;
  } catch (const std::exception& e) {
    error = std::string("hid: ") + e.what();
    driver_.reset();
    transport_->close();
    return false;
  }
}

void HidHapticDevice::close() {
  if (driver_ != nullptr && connected_) driver_->stop(*transport_);
  driver_.reset();
  connected_ = false;
  transport_->close();
}

void HidHapticDevice::lose() {
  connected_ = false;
}

sg::haptics::DeviceState HidHapticDevice::read() {
  sg::haptics::DeviceState state;
  if (!connected_) return state;
  if (!driver_->read(*transport_, state)) {
    lose();
    return sg::haptics::DeviceState{};
  }
  // Stamped only when fresh, so a servo loop's staleness check sees the age of the last real
  // report.
  if (state.valid) {
    state.timestampNs = std::chrono::duration_cast<std::chrono::nanoseconds>(
                            std::chrono::steady_clock::now().time_since_epoch())
                            .count();
  }
  return state;
}

bool HidHapticDevice::write(const glm::dvec3& forceN) {
  if (!connected_) return false;
  const bool finite = std::isfinite(forceN.x) && std::isfinite(forceN.y) && std::isfinite(forceN.z);
  if (!driver_->write(*transport_, finite ? forceN : glm::dvec3(0.0))) {
    lose();
    return false;
  }
  return true;
}

std::vector<sg::haptics::DeviceInfo> HidHapticDevice::enumerate() {
  std::vector<sg::haptics::DeviceInfo> devices;
  try {
    for (const HidDeviceInfo& info : transport_->enumerate()) {
      const auto support = classifyHidDevice(info);
      if (!support) continue;
      sg::haptics::DeviceInfo device;
      device.uri = formatHidUri(info.vendorId, info.productId, info.serial);
      std::string strings = info.manufacturer;
      if (!info.product.empty()) strings += (strings.empty() ? "" : " ") + info.product;
      device.description = (strings.empty() ? support->name : strings) + " (" +
                           protocolName(support->protocol) + ")";
      devices.push_back(std::move(device));
    }
  } catch (...) {
    // Enumeration is best effort; an exception must not cross the plugin boundary.
  }
  return devices;
}

void HidHapticDevice::setWatchdog(int milliseconds) {
  watchdogMs_ = milliseconds;
  if (driver_ != nullptr) driver_->setWatchdog(milliseconds);
}

}  // namespace hes::hid

HES_PLUGIN(HES_PLUGIN_DEVICE, "hid", "hid",
           "HID haptic devices: raw-HID 3-DOF arms, HID PID force feedback",
           hes::hid::HidHapticDevice)
