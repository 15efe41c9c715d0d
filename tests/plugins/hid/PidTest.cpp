#include <gtest/gtest.h>

#include "EmulatedFirmware.h"
#include "HidHapticDevice.h"
#include "PidDriver.h"

using hes::hid::EmulatedHidDevice;
using hes::hid::EmulatedTransport;
using hes::hid::HidHapticDevice;
using hid_test::EmulatedPidJoystick;
using Kind = EmulatedHidDevice::EventKind;
using Bytes = std::vector<std::uint8_t>;

namespace {

struct PidRig {
  std::shared_ptr<EmulatedPidJoystick> joystick = std::make_shared<EmulatedPidJoystick>();
  std::unique_ptr<HidHapticDevice> device;

  PidRig() {
    auto transport = std::make_unique<EmulatedTransport>();
    transport->add(joystick);
    device = std::make_unique<HidHapticDevice>(std::move(transport));
  }
  void open() {
    std::string error;
    ASSERT_TRUE(device->open("hid:1209:0002", error)) << error;
  }
};

Bytes setEffect(std::uint8_t block, std::uint8_t axes, std::uint8_t direction) {
  return {0x01, block, 0x01, 0xFF, 0xFF, 0, 0, 0, 0, 0xFF, 0xFF, axes, direction, 0};
}

}  // namespace

TEST(HidPid, OpenSendsControlCreateBlockLoadSetEffectStart) {
  PidRig rig;
  rig.open();
  EXPECT_EQ(rig.device->protocol(), hes::hid::HidProtocol::Pid);
  const std::vector<EmulatedHidDevice::Event> expected{
      {Kind::Output, {0x0C, 4}},                 // Device Control: reset
      {Kind::Output, {0x0C, 1}},                 // Device Control: enable actuators
      {Kind::SetFeature, {0x05, 0x01, 0, 0}},    // Create New Effect: constant force
      {Kind::GetFeature, {0x06}},                // PID Block Load
      {Kind::Output, setEffect(1, 0x01, 0x40)},  // Set Effect: X only, 90 deg, infinite
      {Kind::Output, {0x05, 1, 0, 0}},           // Set Constant Force: 0
      {Kind::Output, {0x0A, 1, 1, 1}},           // Effect Operation: start once
      {Kind::SetFeature, {0x05, 0x01, 0, 0}},
      {Kind::GetFeature, {0x06}},
      {Kind::Output, setEffect(2, 0x02, 0x80)},  // Y only, 180 deg
      {Kind::Output, {0x05, 2, 0, 0}},
      {Kind::Output, {0x0A, 2, 1, 1}},
  };
  const auto& transcript = rig.joystick->transcript();
  ASSERT_EQ(transcript.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(transcript[i].kind, expected[i].kind) << i;
    EXPECT_EQ(transcript[i].bytes, expected[i].bytes) << i;
  }
  EXPECT_TRUE(rig.joystick->actuatorsEnabled());
  EXPECT_TRUE(rig.joystick->running(1));
  EXPECT_TRUE(rig.joystick->running(2));
  EXPECT_EQ(rig.joystick->resets(), 1);
  const auto spec = rig.device->spec();
  EXPECT_EQ(spec.degreesOfFreedom, 2);
  EXPECT_FALSE(spec.hasWatchdog);
}

TEST(HidPid, EachTickSetsTheConstantForceAlongBothAxes) {
  PidRig rig;
  rig.open();
  rig.joystick->clearTranscript();
  // Full scale is 1 N: 0.5 N right is +5000 on X; 0.25 N up is the stick pushed forward, -Y.
  ASSERT_TRUE(rig.device->write({0.5, 0.25, 9.0}));
  const auto& transcript = rig.joystick->transcript();
  ASSERT_EQ(transcript.size(), 2u);
  EXPECT_EQ(transcript[0].bytes, (Bytes{0x05, 1, 0x88, 0x13}));  // 5000
  EXPECT_EQ(transcript[1].bytes, (Bytes{0x05, 2, 0x3C, 0xF6}));  // -2500
  EXPECT_EQ(rig.joystick->magnitude(1), 5000);
  EXPECT_EQ(rig.joystick->magnitude(2), -2500);
  // Beyond full scale: clamped to +-10000.
  ASSERT_TRUE(rig.device->write({-3.0, -7.0, 0.0}));
  EXPECT_EQ(rig.joystick->magnitude(1), -10000);
  EXPECT_EQ(rig.joystick->magnitude(2), 10000);
  ASSERT_TRUE(rig.device->write({0.0, 0.0, 0.0}));
  EXPECT_EQ(rig.joystick->magnitude(1), 0);
  EXPECT_EQ(rig.joystick->magnitude(2), 0);
}

TEST(HidPid, StickPositionMapsToXAndY) {
  PidRig rig;
  rig.open();
  rig.joystick->sendStick(32767, -32767, 0x3);  // right and forward
  const auto state = rig.device->read();
  ASSERT_TRUE(state.valid);
  EXPECT_NEAR(state.positionM.x, 0.05, 1e-12);
  EXPECT_NEAR(state.positionM.y, 0.05, 1e-12);
  EXPECT_EQ(state.positionM.z, 0.0);
  EXPECT_EQ(state.buttons, 0x3u);
}

TEST(HidPid, OtherAndMalformedInputReportsAreIgnored) {
  PidRig rig;
  rig.open();
  rig.joystick->pushInput({0x02, 0x01, 0x00});  // PID State report
  rig.joystick->pushInput({0x01, 0x10});        // short joystick report
  EXPECT_FALSE(rig.device->read().valid);
  rig.joystick->sendStick(0, 16384, 0);
  rig.joystick->pushInput({0x02, 0x01, 0x00});
  const auto state = rig.device->read();
  ASSERT_TRUE(state.valid);
  EXPECT_NEAR(state.positionM.y, -0.05 * 16384 / 32767.0, 1e-12);
  EXPECT_TRUE(rig.device->connected());
}

TEST(HidPid, ABlockLoadFailureFailsOpenWithAClearMessage) {
  PidRig rig;
  rig.joystick->failBlockLoad(2);
  std::string error;
  EXPECT_FALSE(rig.device->open("hid:1209:0002", error));
  EXPECT_NE(error.find("PID Block Load refused the constant-force effect"), std::string::npos)
      << error;
  EXPECT_NE(error.find("effect memory full"), std::string::npos) << error;
  EXPECT_FALSE(rig.device->connected());
  EXPECT_FALSE(rig.device->write({1, 0, 0}));
  // The device is left with its actuators off.
  EXPECT_FALSE(rig.joystick->actuatorsEnabled());
  EXPECT_EQ(rig.joystick->transcript().back().bytes, (Bytes{0x0C, 2}));
}

TEST(HidPid, ABlockLoadStallFailsOpen) {
  // A device that refuses Create New Effect outright (no PID support behind the usage page).
  class Refusing : public EmulatedPidJoystick {
   public:
    bool onSetFeature(const std::uint8_t*, std::size_t) override { return false; }
  };
  auto joystick = std::make_shared<Refusing>();
  auto transport = std::make_unique<EmulatedTransport>();
  transport->add(joystick);
  HidHapticDevice device(std::move(transport));
  std::string error;
  EXPECT_FALSE(device.open("hid", error));
  EXPECT_NE(error.find("Create New Effect"), std::string::npos) << error;
}

TEST(HidPid, CloseStopsTheEffectsAndDisablesTheActuators) {
  PidRig rig;
  rig.open();
  ASSERT_TRUE(rig.device->write({0.5, 0.5, 0}));
  rig.joystick->clearTranscript();
  rig.device->close();
  const auto& transcript = rig.joystick->transcript();
  ASSERT_EQ(transcript.size(), 3u);
  EXPECT_EQ(transcript[0].bytes, (Bytes{0x0A, 1, 3, 1}));  // stop
  EXPECT_EQ(transcript[1].bytes, (Bytes{0x0A, 2, 3, 1}));
  EXPECT_EQ(transcript[2].bytes, (Bytes{0x0C, 2}));  // disable actuators
  EXPECT_FALSE(rig.joystick->running(1));
  EXPECT_FALSE(rig.joystick->running(2));
  EXPECT_FALSE(rig.joystick->actuatorsEnabled());
}

TEST(HidPid, DisconnectWhileRendering) {
  PidRig rig;
  rig.open();
  ASSERT_TRUE(rig.device->write({0.1, 0, 0}));
  rig.joystick->disconnect();
  EXPECT_FALSE(rig.device->write({0.2, 0, 0}));
  EXPECT_FALSE(rig.device->connected());
  EXPECT_FALSE(rig.device->read().valid);
  rig.device->close();
}

TEST(HidPid, MagnitudeEncoding) {
  const hes::hid::PidLayout layout;
  EXPECT_EQ(hes::hid::pidMagnitude(layout, 0.12345), 1235);
  EXPECT_EQ(hes::hid::pidMagnitude(layout, -0.00004), 0);
  EXPECT_EQ(hes::hid::pidMagnitude(layout, std::nan("")), 0);
  EXPECT_EQ(hes::hid::pidMagnitude(layout, 1e300), 10000);
  hes::hid::PidLayout stronger = layout;
  stronger.fullScaleForceN = 4.0;
  EXPECT_EQ(hes::hid::pidMagnitude(stronger, 1.0), 2500);
}
