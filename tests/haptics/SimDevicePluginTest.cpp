#include <gtest/gtest.h>

#include "sg/haptics/HapticDevice.h"
#include "sg/haptics/ScriptedDevice.h"
#include "sg/io/Registry.h"

using namespace sg::haptics;

TEST(SimDevicePlugin, RegistryFindsItAsADevice) {
  sg::Registry registry;
  const sg::PluginRecord* record = registry.findPlugin(HES_PLUGIN_DEVICE, "sim");
  ASSERT_NE(record, nullptr) << registry.describeSearch();
  EXPECT_EQ(record->name, "sim");
  ASSERT_NE(record->create, nullptr);
  sg::ref_ptr<sg::Object> made(record->create());
  auto* device = dynamic_cast<HapticDevice*>(made.get());
  ASSERT_NE(device, nullptr);
  EXPECT_EQ(device->spec().name, "sim");
  const auto devices = device->enumerate();
  ASSERT_EQ(devices.size(), 1u);
  EXPECT_EQ(devices[0].uri, "sim");
  std::string error;
  EXPECT_TRUE(device->open("sim", error)) << error;
  EXPECT_FALSE(device->open("hid:1234:5678", error));
  EXPECT_NE(error.find("hid:1234:5678"), std::string::npos);
  // The plugin's object is libsg's scripted device, so the viewer can move its tip.
  EXPECT_NE(dynamic_cast<ScriptedDevice*>(made.get()), nullptr);
}

TEST(ScriptedDevice, FollowsWaypointsLinearly) {
  auto device = ScriptedDevice::create();
  device->setManualTimeNs(0);
  device->setScript({{0.0, {0, 0, 0}}, {1.0, {1, 0, 0}}, {2.0, {1, 2, 0}}});
  EXPECT_EQ(device->scriptDurationS(), 2.0);
  device->setManualTimeNs(500'000'000);
  DeviceState s = device->read();
  EXPECT_TRUE(s.valid);
  EXPECT_NEAR(s.positionM.x, 0.5, 1e-12);
  EXPECT_EQ(s.timestampNs, 500'000'000);
  device->setManualTimeNs(1'500'000'000);
  s = device->read();
  EXPECT_NEAR(s.positionM.y, 1.0, 1e-12);
  EXPECT_NEAR(s.velocityMPerS.y, 1.0, 1e-9);  // estimated from the last read
  device->setManualTimeNs(5'000'000'000);
  EXPECT_EQ(device->read().positionM, glm::dvec3(1, 2, 0));  // holds the last
}

TEST(ScriptedDevice, PokeGoesInToTheDepthAndBack) {
  std::vector<Waypoint> script;
  ScriptedDevice::appendPoke(script, {0, 0, 0}, {0, 0, 2}, 0.01, 0.004, 0.1, 0.05);
  ASSERT_GE(script.size(), 4u);
  double lowest = 1.0;
  for (const auto& w : script)
    lowest = std::min(lowest, w.positionM.z);
  EXPECT_NEAR(lowest, -0.004, 1e-12);
  EXPECT_NEAR(script.back().positionM.z, 0.01, 1e-12);
  // 10 mm + 4 mm in and out at 0.1 m/s, and the hold.
  EXPECT_NEAR(script.back().timeS, 2 * 0.014 / 0.1 + 0.05, 1e-9);
}

TEST(ScriptedDevice, TargetPositionStallAndDisconnect) {
  auto device = ScriptedDevice::create();
  device->setTargetPosition({0.01, 0.02, 0.03});
  EXPECT_EQ(device->read().positionM, glm::dvec3(0.01, 0.02, 0.03));
  device->setStalled(true);
  EXPECT_FALSE(device->read().valid);
  device->setStalled(false);
  EXPECT_TRUE(device->write({0, 0, 1}));
  EXPECT_EQ(device->lastForce(), glm::dvec3(0, 0, 1));
  device->setConnected(false);
  EXPECT_FALSE(device->connected());
  EXPECT_FALSE(device->write({0, 0, 1}));
  EXPECT_FALSE(device->read().valid);
}
