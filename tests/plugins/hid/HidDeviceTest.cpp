#include <gtest/gtest.h>

#include "EmulatedFirmware.h"
#include "HidHapticDevice.h"
#include "HidUri.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Registry.h"

using hes::hid::EmulatedTransport;
using hes::hid::HidHapticDevice;
using hid_test::EmulatedArm;
using hid_test::EmulatedPidJoystick;

namespace {

std::shared_ptr<hes::hid::EmulatedHidDevice> keyboard() {
  hes::hid::HidDeviceInfo info;
  info.vendorId = 0x046D;
  info.productId = 0xC31C;
  info.manufacturer = "Logitech";
  info.product = "Keyboard";
  info.usagePage = 0x0001;
  info.usage = 0x0006;
  return std::make_shared<hes::hid::EmulatedHidDevice>(info);
}

}  // namespace

TEST(HidDevice, EnumerateListsSupportedDevicesOnly) {
  auto transport = std::make_unique<EmulatedTransport>();
  transport->add(keyboard());
  transport->add(std::make_shared<EmulatedArm>());
  transport->add(std::make_shared<EmulatedPidJoystick>());
  HidHapticDevice device(std::move(transport));
  const auto found = device.enumerate();
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].uri, "hid:1209:0001:ARM1");
  EXPECT_EQ(found[0].description, "HES test emulated arm (raw-HID 3-DOF arm protocol)");
  EXPECT_EQ(found[1].uri, "hid:1209:0002:JOY1");
  EXPECT_EQ(found[1].description, "HES test emulated FFB joystick (HID PID constant force)");
}

TEST(HidDevice, PlainHidPicksTheFirstSupportedDevice) {
  auto arm = std::make_shared<EmulatedArm>();
  auto transport = std::make_unique<EmulatedTransport>();
  transport->add(keyboard());
  transport->add(arm);
  HidHapticDevice device(std::move(transport));
  std::string error;
  ASSERT_TRUE(device.open("hid", error)) << error;
  EXPECT_EQ(arm->outputs().size(), 1u);
}

TEST(HidDevice, SerialChoosesAmongIdenticalDevices) {
  auto a = std::make_shared<EmulatedArm>(hid_test::armInfo("A"));
  auto b = std::make_shared<EmulatedArm>(hid_test::armInfo("B"));
  auto transport = std::make_unique<EmulatedTransport>();
  transport->add(a);
  transport->add(b);
  HidHapticDevice device(std::move(transport));
  std::string error;
  ASSERT_TRUE(device.open("hid:1209:0001:B", error)) << error;
  EXPECT_TRUE(a->outputs().empty());
  EXPECT_EQ(b->outputs().size(), 1u);
  // Upper case and 0x prefixes are accepted.
  ASSERT_TRUE(device.open("hid:0x1209:0X0001:A", error)) << error;
  EXPECT_EQ(a->outputs().size(), 1u);
}

TEST(HidDevice, AnAbsentDeviceGivesAClearError) {
  auto transport = std::make_unique<EmulatedTransport>();
  transport->add(std::make_shared<EmulatedArm>());
  HidHapticDevice device(std::move(transport));
  std::string error;
  EXPECT_FALSE(device.open("hid:dead:beef", error));
  EXPECT_EQ(error, "hid: no device hid:dead:beef present");
  EXPECT_FALSE(device.open("hid:1209:0001:NOPE", error));
  EXPECT_EQ(error, "hid: no device hid:1209:0001:NOPE present");
  EXPECT_FALSE(device.connected());
}

TEST(HidDevice, AnUnsupportedDeviceIsRefusedByName) {
  auto transport = std::make_unique<EmulatedTransport>();
  transport->add(keyboard());
  HidHapticDevice device(std::move(transport));
  std::string error;
  EXPECT_FALSE(device.open("hid:046d:c31c", error));
  EXPECT_NE(error.find("046d:c31c (Logitech Keyboard) is neither"), std::string::npos) << error;
  EXPECT_FALSE(device.open("hid", error));
  EXPECT_NE(error.find("no supported HID haptic device present (1 HID devices seen"),
            std::string::npos)
      << error;
}

TEST(HidDevice, BadUrisAreRefused) {
  HidHapticDevice device(std::make_unique<EmulatedTransport>());
  std::string error;
  EXPECT_FALSE(device.open("sim", error));
  EXPECT_NE(error.find("not a hid device URI: 'sim'"), std::string::npos) << error;
  EXPECT_FALSE(device.open("hid:1209", error));
  EXPECT_NE(error.find("no product ID"), std::string::npos) << error;
  EXPECT_FALSE(device.open("hid:12g9:0001", error));
  EXPECT_NE(error.find("hexadecimal"), std::string::npos) << error;
  EXPECT_FALSE(device.open("hid:12345:0001", error));
  EXPECT_FALSE(device.open("hid::0001", error));
}

TEST(HidDevice, NothingOpenReadsInvalidAndWritesFail) {
  HidHapticDevice device(std::make_unique<EmulatedTransport>());
  EXPECT_FALSE(device.connected());
  EXPECT_FALSE(device.read().valid);
  EXPECT_FALSE(device.write({0, 0, 0}));
  device.close();
  device.setWatchdog(10);
}

TEST(HidDevice, UriFormatting) {
  EXPECT_EQ(hes::hid::formatHidUri(0x1209, 0x1, ""), "hid:1209:0001");
  EXPECT_EQ(hes::hid::formatHidUri(0xABCD, 0xEF01, "S/N 7"), "hid:abcd:ef01:S/N 7");
  hes::hid::HidUri uri;
  std::string error;
  ASSERT_TRUE(hes::hid::parseHidUri("hid:abcd:ef01:S:N", uri, error));
  EXPECT_FALSE(uri.any);
  EXPECT_EQ(uri.vendorId, 0xABCD);
  EXPECT_EQ(uri.productId, 0xEF01);
  EXPECT_EQ(uri.serial, "S:N");  // everything after the second colon
}

// The built plugin, through the registry the viewer uses.
TEST(HidDevice, PluginLoadsAsADeviceForTheHidScheme) {
  sg::Registry registry;
  const sg::PluginRecord* record = registry.findPlugin(HES_PLUGIN_DEVICE, "hid");
  ASSERT_NE(record, nullptr) << registry.describeSearch();
  ASSERT_NE(record->create, nullptr);
  sg::ref_ptr<sg::Object> object(record->create());
  auto* device = dynamic_cast<sg::haptics::HapticDevice*>(object.get());
  ASSERT_NE(device, nullptr);
  EXPECT_EQ(device->spec().degreesOfFreedom, 3);
  const auto found = device->enumerate();
  std::string error;
  if (found.empty()) {
    EXPECT_FALSE(device->open("hid", error));
    EXPECT_NE(error.find("no supported HID haptic device"), std::string::npos) << error;
  }
  EXPECT_FALSE(device->open("hid:1209:00ff:no-such-serial", error));
  EXPECT_FALSE(error.empty());
}
