#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "EmulatedTransport.h"
#include "PidProtocol.h"
#include "RawArmProtocol.h"

namespace hid_test {

using hes::hid::HidDeviceInfo;

HidDeviceInfo armInfo(const std::string& serial = "ARM1");
HidDeviceInfo pidInfo(const std::string& serial = "JOY1");

// Firmware of a raw-HID 3-DOF arm: reports its encoder counts (on request, or once per host
// poll when streaming, as a 1 kHz device would) and keeps the last output report.
class EmulatedArm : public hes::hid::EmulatedHidDevice {
 public:
  explicit EmulatedArm(HidDeviceInfo info = armInfo()) : EmulatedHidDevice(std::move(info)) {}

  void setCounts(std::array<std::int32_t, 3> counts) { counts_ = counts; }
  void setButtons(std::uint8_t buttons) { buttons_ = buttons; }
  void setStatus(std::uint8_t status) { status_ = status; }
  void setStreaming(bool streaming) { streaming_ = streaming; }
  // Queues one report with the current counts.
  void sendReport();

  void onHostPoll() override {
    if (streaming_) sendReport();
  }
  void onOutputReport(const std::uint8_t* report, std::size_t length) override;

  const std::vector<hes::hid::RawArmOutput>& outputs() const { return outputs_; }
  int malformedOutputs() const { return malformedOutputs_; }

 private:
  std::array<std::int32_t, 3> counts_{};
  std::uint8_t sequence_ = 0;
  std::uint8_t buttons_ = 0;
  std::uint8_t status_ = hes::hid::kRawArmStatusEnabled;
  bool streaming_ = false;
  std::vector<hes::hid::RawArmOutput> outputs_;
  int malformedOutputs_ = 0;
};

// Firmware of a HID PID joystick with the common layout: hands out effect blocks 1, 2, ... on
// Create New Effect, answers PID Block Load with them (or with a chosen failure status) and keeps
// the constant-force magnitude per block and which blocks run.
class EmulatedPidJoystick : public hes::hid::EmulatedHidDevice {
 public:
  explicit EmulatedPidJoystick(HidDeviceInfo info = pidInfo())
      : EmulatedHidDevice(std::move(info)) {}

  void failBlockLoad(std::uint8_t status) { blockLoadStatus_ = status; }
  void sendStick(std::int16_t x, std::int16_t y, std::uint16_t buttons);

  bool onSetFeature(const std::uint8_t* report, std::size_t length) override;
  int onGetFeature(std::uint8_t* buffer, std::size_t capacity) override;
  void onOutputReport(const std::uint8_t* report, std::size_t length) override;

  bool actuatorsEnabled() const { return actuatorsEnabled_; }
  bool running(std::uint8_t block) const { return block < 8 && running_[block]; }
  std::int16_t magnitude(std::uint8_t block) const { return block < 8 ? magnitude_[block] : 0; }
  int resets() const { return resets_; }

 private:
  hes::hid::PidLayout layout_ = hes::hid::kCommonPidLayout;
  std::uint8_t blockLoadStatus_ = 1;
  std::uint8_t nextBlock_ = 1;
  std::uint8_t pendingBlock_ = 0;
  bool actuatorsEnabled_ = false;
  int resets_ = 0;
  std::array<bool, 8> running_{};
  std::array<std::int16_t, 8> magnitude_{};
};

}  // namespace hid_test
