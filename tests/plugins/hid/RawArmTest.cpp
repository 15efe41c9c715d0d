#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "ArmKinematics.h"
#include "EmulatedFirmware.h"
#include "HidHapticDevice.h"

using hes::hid::EmulatedTransport;
using hes::hid::HidHapticDevice;
using hid_test::EmulatedArm;

namespace {

std::int64_t steadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::array<double, 3> asDouble(const std::array<std::int32_t, 3>& counts) {
  return {double(counts[0]), double(counts[1]), double(counts[2])};
}

struct ArmRig {
  std::shared_ptr<EmulatedArm> arm = std::make_shared<EmulatedArm>();
  std::unique_ptr<HidHapticDevice> device;

  ArmRig() {
    auto transport = std::make_unique<EmulatedTransport>();
    transport->add(arm);
    device = std::make_unique<HidHapticDevice>(std::move(transport));
  }
  void open(const std::string& uri = "hid") {
    std::string error;
    ASSERT_TRUE(device->open(uri, error)) << error;
  }
};

}  // namespace

TEST(HidRawArm, OpenArmsTheWatchdogWithAmplifiersOff) {
  ArmRig rig;
  rig.open();
  EXPECT_TRUE(rig.device->connected());
  EXPECT_EQ(rig.device->protocol(), hes::hid::HidProtocol::RawArm);
  const auto spec = rig.device->spec();
  EXPECT_EQ(spec.degreesOfFreedom, 3);
  EXPECT_TRUE(spec.hasWatchdog);
  ASSERT_EQ(rig.arm->outputs().size(), 1u);
  const auto& first = rig.arm->outputs()[0];
  EXPECT_FALSE(first.enable);
  EXPECT_EQ(first.currentsMa, (std::array<std::int16_t, 3>{0, 0, 0}));
  EXPECT_EQ(first.watchdogMs, 20);
}

TEST(HidRawArm, PositionComesFromTheEncoderCounts) {
  ArmRig rig;
  rig.open();
  const std::array<std::int32_t, 3> counts{1200, -300, 450};
  rig.arm->setCounts(counts);
  rig.arm->setButtons(0x5);
  rig.arm->sendReport();
  const std::int64_t before = steadyNowNs();
  const auto state = rig.device->read();
  ASSERT_TRUE(state.valid);
  const glm::dvec3 expected = forwardKinematics(hes::hid::ArmGeometry{}, asDouble(counts));
  EXPECT_NEAR(state.positionM.x, expected.x, 1e-12);
  EXPECT_NEAR(state.positionM.y, expected.y, 1e-12);
  EXPECT_NEAR(state.positionM.z, expected.z, 1e-12);
  EXPECT_EQ(state.buttons, 0x5u);
  EXPECT_GE(state.timestampNs, before);
  EXPECT_LE(state.timestampNs, steadyNowNs());
}

TEST(HidRawArm, NewestReportIsUsedAndStaleOnesDrained) {
  ArmRig rig;
  rig.open();
  for (int i = 1; i <= 5; ++i) {
    rig.arm->setCounts({100 * i, 0, 0});
    rig.arm->sendReport();
  }
  const auto state = rig.device->read();
  ASSERT_TRUE(state.valid);
  const glm::dvec3 newest = forwardKinematics(hes::hid::ArmGeometry{}, {500, 0, 0});
  EXPECT_NEAR(state.positionM.x, newest.x, 1e-12);
  EXPECT_EQ(rig.arm->pendingInputs(), 0u);
  // Nothing new: not valid, no timestamp, still connected.
  const auto next = rig.device->read();
  EXPECT_FALSE(next.valid);
  EXPECT_EQ(next.timestampNs, 0);
  EXPECT_TRUE(rig.device->connected());
}

TEST(HidRawArm, ForceBecomesMotorCurrentsAtTheLastPose) {
  ArmRig rig;
  rig.open();
  rig.arm->sendReport();  // home pose
  ASSERT_TRUE(rig.device->read().valid);
  ASSERT_TRUE(rig.device->write({0, 0, 1}));
  const auto& out = rig.arm->outputs().back();
  EXPECT_TRUE(out.enable);
  EXPECT_EQ(out.currentsMa, (std::array<std::int16_t, 3>{0, -660, 0}));
  // A NaN force is sent as zero, not as garbage.
  ASSERT_TRUE(rig.device->write({std::nan(""), 0, 0}));
  EXPECT_EQ(rig.arm->outputs().back().currentsMa, (std::array<std::int16_t, 3>{0, 0, 0}));
}

TEST(HidRawArm, NoPoseYetKeepsTheAmplifiersOff) {
  ArmRig rig;
  rig.open();
  ASSERT_TRUE(rig.device->write({0, 0, 2}));
  EXPECT_FALSE(rig.arm->outputs().back().enable);
  EXPECT_EQ(rig.arm->outputs().back().currentsMa, (std::array<std::int16_t, 3>{0, 0, 0}));
}

TEST(HidRawArm, EveryReportCarriesTheKeepAliveAndWatchdogPeriod) {
  ArmRig rig;
  rig.device->setWatchdog(50);  // before open: applied on open
  rig.open();
  rig.arm->setStreaming(true);
  for (int i = 0; i < 200; ++i) {
    (void)rig.device->read();
    ASSERT_TRUE(rig.device->write({0, 0, 0.1}));
  }
  const auto& outputs = rig.arm->outputs();
  ASSERT_EQ(outputs.size(), 201u);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    EXPECT_EQ(outputs[i].watchdogMs, 50);
    EXPECT_EQ(outputs[i].keepAlive, i % 128) << i;  // 7 bits, wraps
  }
  rig.device->setWatchdog(5000);  // more than the byte holds: clamped
  ASSERT_TRUE(rig.device->write({0, 0, 0}));
  EXPECT_EQ(rig.arm->outputs().back().watchdogMs, 255);
  rig.device->setWatchdog(0);
  ASSERT_TRUE(rig.device->write({0, 0, 0}));
  EXPECT_EQ(rig.arm->outputs().back().watchdogMs, 1);
}

TEST(HidRawArm, DisconnectInTheMiddleOfAPoke) {
  ArmRig rig;
  rig.open();
  rig.arm->setStreaming(true);
  int tick = 0;
  for (; tick < 100; ++tick) {
    if (tick == 60) rig.arm->disconnectAfter(1);  // unplugged at the next host call
    const auto state = rig.device->read();
    const bool written = rig.device->write({0, 0, 0.02 * tick});
    if (tick < 60) {
      ASSERT_TRUE(state.valid);
      ASSERT_TRUE(written);
    } else {
      EXPECT_FALSE(state.valid);
      EXPECT_FALSE(written);
      EXPECT_FALSE(rig.device->connected());
    }
  }
  // Gone stays gone, and closing a lost device is harmless.
  EXPECT_FALSE(rig.device->read().valid);
  EXPECT_FALSE(rig.device->write({0, 0, 0}));
  rig.device->close();
  EXPECT_TRUE(rig.device->enumerate().empty());
  std::string error;
  EXPECT_FALSE(rig.device->open("hid", error));
  EXPECT_NE(error.find("no supported HID haptic device"), std::string::npos) << error;
}

TEST(HidRawArm, DisconnectOnTheWriteSide) {
  ArmRig rig;
  rig.open();
  rig.arm->setStreaming(true);
  ASSERT_TRUE(rig.device->read().valid);
  rig.arm->disconnectAfter(1);
  EXPECT_FALSE(rig.device->write({0, 0, 1}));
  EXPECT_FALSE(rig.device->connected());
  EXPECT_FALSE(rig.device->read().valid);
}

TEST(HidRawArm, ADeviceThatStopsSendingReadsInvalid) {
  ArmRig rig;
  rig.open();
  rig.arm->setStreaming(true);
  std::int64_t lastValid = 0;
  for (int i = 0; i < 20; ++i) {
    const auto state = rig.device->read();
    ASSERT_TRUE(state.valid);
    lastValid = state.timestampNs;
  }
  rig.arm->stopSending(true);
  for (int i = 0; i < 20; ++i) {
    const auto state = rig.device->read();
    EXPECT_FALSE(state.valid);
    EXPECT_TRUE(rig.device->write({0, 0, 1}));  // still plugged in
  }
  EXPECT_TRUE(rig.device->connected());
  EXPECT_GT(lastValid, 0);
  rig.arm->stopSending(false);
  EXPECT_TRUE(rig.device->read().valid);
}

TEST(HidRawArm, ALaggingDeviceDeliversLate) {
  ArmRig rig;
  rig.open();
  rig.arm->setLag(std::chrono::milliseconds(30));
  rig.arm->sendReport();
  EXPECT_FALSE(rig.device->read().valid);
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  EXPECT_TRUE(rig.device->read().valid);
}

TEST(HidRawArm, MalformedReportsAreIgnored) {
  ArmRig rig;
  rig.open();
  rig.arm->pushInput({0x01, 0x00, 0x10});                                               // short
  rig.arm->pushInput(std::vector<std::uint8_t>(16, 0x07));                              // wrong ID
  rig.arm->pushInput(std::vector<std::uint8_t>(16, 0x00));                              // ID 0
  rig.arm->pushInput(std::vector<std::uint8_t>(hes::hid::kRawArmInputSize - 1, 0x01));  // one short
  EXPECT_FALSE(rig.device->read().valid);
  EXPECT_TRUE(rig.device->connected());
  // A good report among bad ones is still found; one padded past its size is accepted.
  rig.arm->setCounts({800, 0, 0});
  rig.arm->sendReport();
  rig.arm->pushInput({0xFF});
  auto state = rig.device->read();
  ASSERT_TRUE(state.valid);
  EXPECT_NEAR(state.positionM.x, forwardKinematics(hes::hid::ArmGeometry{}, {800, 0, 0}).x, 1e-12);
  std::vector<std::uint8_t> padded(64, 0);
  padded[0] = hes::hid::kRawArmInputReportId;
  rig.arm->pushInput(padded);
  EXPECT_TRUE(rig.device->read().valid);
}

TEST(HidRawArm, AFaultStatusReadsInvalid) {
  ArmRig rig;
  rig.open();
  rig.arm->setStatus(hes::hid::kRawArmStatusFault);
  rig.arm->sendReport();
  EXPECT_FALSE(rig.device->read().valid);
}

TEST(HidRawArm, CloseSwitchesTheAmplifiersOff) {
  ArmRig rig;
  rig.open();
  rig.arm->sendReport();
  ASSERT_TRUE(rig.device->read().valid);
  ASSERT_TRUE(rig.device->write({0, 0, 1}));
  ASSERT_TRUE(rig.arm->outputs().back().enable);
  rig.device->close();
  EXPECT_FALSE(rig.arm->outputs().back().enable);
  EXPECT_EQ(rig.arm->outputs().back().currentsMa, (std::array<std::int16_t, 3>{0, 0, 0}));
  EXPECT_FALSE(rig.device->connected());
  EXPECT_FALSE(rig.device->write({0, 0, 1}));
}
