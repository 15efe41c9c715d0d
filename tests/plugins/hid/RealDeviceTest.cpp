#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "HidHapticDevice.h"

// Runs only where a supported HID haptic device is plugged in and readable; it commands zero
// force only, so a real arm never moves on its own.
TEST(HidRealDevice, OpensReadsAndWritesZeroForce) {
  hes::hid::HidHapticDevice device;
  const auto found = device.enumerate();
  if (found.empty()) {
    GTEST_SKIP() << "no supported HID haptic device present (raw-HID arm by VID:PID or HID PID "
                    "usage page 0x0F, readable hidraw node)";
  }
  std::string error;
  ASSERT_TRUE(device.open(found.front().uri, error)) << error;
  device.setWatchdog(20);
  bool sawState = false;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
  while (std::chrono::steady_clock::now() < until) {
    const auto state = device.read();
    sawState = sawState || state.valid;
    ASSERT_TRUE(device.write({0, 0, 0})) << found.front().uri << " was lost";
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(sawState) << found.front().uri << " sent no input report in 0.5 s";
  EXPECT_TRUE(device.connected());
  device.close();
}
