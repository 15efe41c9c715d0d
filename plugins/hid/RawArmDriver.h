#pragma once

#include <array>

#include "ArmKinematics.h"
#include "ProtocolDriver.h"
#include "RawArmProtocol.h"

namespace hes::hid {

// The raw-HID 3-DOF arm (RawArmProtocol.h) with the arm's kinematics.
class RawArmDriver final : public ProtocolDriver {
 public:
  static constexpr int kDefaultWatchdogMs = 20;

  explicit RawArmDriver(ArmGeometry geometry = {}) : geometry_(geometry) {}

  sg::haptics::DeviceSpec spec() const override;
  bool start(HidTransport& transport, std::string& error) override;
  void stop(HidTransport& transport) override;
  bool read(HidTransport& transport, sg::haptics::DeviceState& state) override;
  bool write(HidTransport& transport, const glm::dvec3& forceN) override;
  void setWatchdog(int milliseconds) override;

  const RawArmInput& lastInput() const { return lastInput_; }

 private:
  bool send(HidTransport& transport, const std::array<std::int16_t, 3>& currents, bool enable);

  ArmGeometry geometry_;
  RawArmInput lastInput_;
  std::array<double, 3> counts_{};
  bool haveCounts_ = false;
  std::uint8_t keepAlive_ = 0;
  std::uint8_t watchdogMs_ = kDefaultWatchdogMs;
  std::array<std::uint8_t, 64> inBuffer_{};
  std::array<std::uint8_t, kRawArmOutputSize> outBuffer_{};
};

}  // namespace hes::hid
