#pragma once

#include <memory>

#include "HidDeviceTable.h"
#include "HidTransport.h"
#include "ProtocolDriver.h"
#include "sg/haptics/HapticDevice.h"

namespace hes::hid {

// The `hid` device plugin: raw-HID 3-DOF arms and HID PID constant-force devices over a
// HidTransport (hidapi by default; tests pass an EmulatedTransport).
class HidHapticDevice final : public sg::haptics::HapticDevice {
 public:
  HidHapticDevice();
  explicit HidHapticDevice(std::unique_ptr<HidTransport> transport);
  ~HidHapticDevice() override;

  sg::haptics::DeviceSpec spec() const override;
  bool open(const std::string& uri, std::string& error) override;
  void close() override;
  sg::haptics::DeviceState read() override;
  bool write(const glm::dvec3& forceN) override;
  bool connected() const override { return connected_; }
  std::vector<sg::haptics::DeviceInfo> enumerate() override;
  void setWatchdog(int milliseconds) override;

  // What open() chose; for tests and messages.
  const ProtocolDriver* driver() const { return driver_.get(); }
  HidProtocol protocol() const { return protocol_; }

 private:
  void lose();

  std::unique_ptr<HidTransport> transport_;
  std::unique_ptr<ProtocolDriver> driver_;
  HidProtocol protocol_ = HidProtocol::RawArm;
  bool connected_ = false;
  int watchdogMs_ = 0;  // 0: the driver's default
};

}  // namespace hes::hid
