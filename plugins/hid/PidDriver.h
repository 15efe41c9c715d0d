#pragma once

#include <array>

#include "PidProtocol.h"
#include "ProtocolDriver.h"

namespace hes::hid {

// A HID PID force-feedback device driven with one infinite constant-force effect per actuated
// axis. Mapping to the device frame (x right, y up, z toward the user): stick X is x, stick
// forward (HID -Y) is +y, z is neither sensed nor actuated. Positions are the stick deflection
// scaled to the layout's workspace; forces are magnitudes scaled by its full-scale force.
class PidDriver final : public ProtocolDriver {
 public:
  explicit PidDriver(const PidLayout& layout) : layout_(layout) {}

  sg::haptics::DeviceSpec spec() const override;
  bool start(HidTransport& transport, std::string& error) override;
  void stop(HidTransport& transport) override;
  bool read(HidTransport& transport, sg::haptics::DeviceState& state) override;
  bool write(HidTransport& transport, const glm::dvec3& forceN) override;

  int effectCount() const { return effects_; }
  std::uint8_t effectBlock(int axis) const { return blocks_[axis]; }

 private:
  template <std::size_t N>
  bool sendOutput(HidTransport& transport, const std::array<std::uint8_t, N>& report) {
    return transport.write(report.data(), report.size()) >= 0;
  }
  bool createEffect(HidTransport& transport, int axis, std::string& error);

  PidLayout layout_;
  std::array<std::uint8_t, 2> blocks_{};
  int effects_ = 0;  // effects created (and started) so far
  std::array<std::uint8_t, 64> inBuffer_{};
};

}  // namespace hes::hid
