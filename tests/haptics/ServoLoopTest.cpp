#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "AllocationCounter.h"
#include "HapticTestShapes.h"
#include "sg/haptics/HertzContact.h"
#include "sg/haptics/ScriptedDevice.h"
#include "sg/haptics/ServoLoop.h"
#include "sg/nodes/TissuePresets.h"

using namespace sg::haptics;

namespace {

constexpr std::int64_t kMs = 1'000'000;
int* volatile escape = nullptr;

// A 1 kHz loop on a flat wall (z = 0 in millimetres, facing +z) with a hand-clocked sim device.
struct WallRig {
  explicit WallRig(double rampSeconds = 0.0, double eKPa = 13.0, double damping = 0.1) {
    device = ScriptedDevice::create();
    DeviceSpec spec = device->spec();
    spec.maxContinuousForceN = 100.0;
    device->setSpec(spec);
    config.safety.rampSeconds = rampSeconds;
    config.safety.applicationMaxForceN = 100.0;
    config.safety.slewRateNPerS = 1e9;
    config.realtimePriority = false;
    loop = std::make_unique<ServoLoop>(device, config);
    sg::TissueMaterial material = sg::tissueMaterial(eKPa);
    material.damping = damping;
    loop->setScene(std::make_unique<HapticScene>(
        hes_test::hapticScene(hes_test::floorSquare(1000.0), material)));
  }
  // Ticks at t with the tip at `positionM` (device metres; scene mm = 1000 x).
  const TickRecord& at(std::int64_t t, const glm::dvec3& positionM) {
    device->setTargetPosition(positionM);
    device->setManualTimeNs(t);
    return loop->tick(t);
  }
  // From 2 mm above the wall down to z (metres) at 0.05 m/s; returns the time reached. (A tip
  // that starts inside has its proxy start there too, and feels nothing: so come from outside.)
  std::int64_t pressTo(double z, std::int64_t t) {
    for (double p = 0.002; p > z; p -= 0.00005)
      at(t += kMs, {0, 0, p});
    at(t += kMs, {0, 0, z});
    return t;
  }
  ServoConfig config;
  sg::ref_ptr<ScriptedDevice> device;
  std::unique_ptr<ServoLoop> loop;
};

}  // namespace

TEST(ServoLoop, HertzForceThroughTheLoop) {
  WallRig rig(0.0, 13.0, 0.0);
  std::int64_t t = kMs;
  rig.at(t, {0, 0, 0.01});
  // Press in slowly to 3 mm, then hold still so there is no damping term.
  for (double z = 0.01; z > -0.003; z -= 0.00005)
    rig.at(t += kMs, {0, 0, z});
  TickRecord r;
  for (int i = 0; i < 5; ++i)
    r = rig.at(t += kMs, {0, 0, -0.003});
  ASSERT_TRUE(r.contact);
  EXPECT_NEAR(r.penetrationM, 0.003, 1e-6);
  const double expected = HertzContact::hertzForce(13.0, 0.49, rig.config.tipRadiusM, 0.003);
  EXPECT_NEAR(r.forceN.z, expected, 1e-3 * expected);
  EXPECT_NEAR(r.forceN.x, 0.0, 1e-12);
  EXPECT_EQ(rig.device->lastForce(), r.forceN);
}

// A health key: setMaterial() changes the stiffness at the next ticks without a new snapshot,
// so the proxy stays in contact (a snapshot swap would restart it at the tip, inside, at zero).
TEST(ServoLoop, MaterialOverrideChangesTheForceAndKeepsTheContact) {
  WallRig rig(0.0, 5.0, 0.0);
  std::int64_t t = kMs;
  rig.at(t, {0, 0, 0.01});
  for (double z = 0.01; z > -0.003; z -= 0.00005)
    rig.at(t += kMs, {0, 0, z});
  TickRecord soft;
  for (int i = 0; i < 5; ++i)
    soft = rig.at(t += kMs, {0, 0, -0.003});
  ASSERT_TRUE(soft.contact);
  rig.loop->setMaterial(sg::tissueMaterial(25.0));
  TickRecord hard;
  for (int i = 0; i < 200; ++i)  // the slew limit lets the force rise over some ticks
    hard = rig.at(t += kMs, {0, 0, -0.003});
  ASSERT_TRUE(hard.contact);
  const double expected = HertzContact::hertzForce(25.0, 0.49, rig.config.tipRadiusM, 0.003);
  EXPECT_NEAR(hard.forceN.z, expected, 1e-3 * expected);
  EXPECT_NEAR(hard.forceN.z / soft.forceN.z, 5.0, 0.01);
  rig.loop->clearMaterial();
  TickRecord back;
  for (int i = 0; i < 200; ++i)
    back = rig.at(t += kMs, {0, 0, -0.003});
  EXPECT_NEAR(back.forceN.z, soft.forceN.z, 1e-3 * soft.forceN.z);
}

TEST(ServoLoop, NoForceJumpAtFirstContact) {
  WallRig rig;
  std::int64_t t = kMs;
  double previous = 0.0;
  bool touched = false;
  const double step = 0.1 * 1e-3;  // 0.1 m/s at 1 kHz
  const HertzContact law(HertzContact::parametersFor(sg::tissueMaterial(13.0), 0.005));
  for (double z = 0.002; z > -0.004; z -= step) {
    const TickRecord& r = rig.at(t += kMs, {0, 0, z});
    if (r.contact && !touched) {
      touched = true;
      EXPECT_LT(r.forceMagnitudeN, 1e-3) << "the first contact tick";
    }
    // Never more than the law's own change over one step (plus its damping term).
    const double d = std::max(-z, 0.0);
    EXPECT_LE(std::abs(r.forceMagnitudeN - previous), 2.0 * law.stiffness(d + step) * step + 2e-3)
        << "at z " << z;
    previous = r.forceMagnitudeN;
  }
  EXPECT_TRUE(touched);
  EXPECT_GT(previous, 0.1);
}

TEST(ServoLoop, WallIsPassiveOverAClosedPoke) {
  for (double damping : {0.0, 0.1, 0.5})
    for (double speed : {0.02, 0.1, 0.5}) {
      WallRig rig(0.0, 25.0, damping);
      std::int64_t t = kMs;
      const double step = speed * 1e-3;
      // In to 6 mm and out again, with the device force held over each tick (zero-order hold).
      std::vector<double> path;
      for (double z = 0.003; z > -0.006; z -= step)
        path.push_back(z);
      for (double z = -0.006; z < 0.003; z += step)
        path.push_back(z);
      double work = 0.0;  // done by the hand on the wall
      glm::dvec3 force(0.0);
      double peak = 0.0;
      for (std::size_t i = 0; i < path.size(); ++i) {
        if (i > 0) work += -force.z * (path[i] - path[i - 1]);
        force = rig.at(t += kMs, {0, 0, path[i]}).forceN;
        peak = std::max(peak, force.z);
      }
      EXPECT_GT(peak, 0.3);
      EXPECT_GE(work, 0.0) << "damping " << damping << " speed " << speed
                           << ": the wall gave back more energy than it took";
    }
}

TEST(ServoLoop, StalledDeviceGivesZeroForceWithinFiveMilliseconds) {
  WallRig rig;
  std::int64_t t = rig.pressTo(-0.003, kMs);
  for (int i = 0; i < 50; ++i)
    rig.at(t += kMs, {0, 0, -0.003});
  ASSERT_GT(rig.loop->tick(t += kMs).forceMagnitudeN, 0.1);
  const std::int64_t lastFresh = t;
  rig.device->setStalled(true);
  std::int64_t zeroAt = -1;
  for (int i = 0; i < 20; ++i) {
    t += kMs;
    rig.device->setManualTimeNs(t);
    const TickRecord& r = rig.loop->tick(t);
    if (r.forceMagnitudeN == 0.0 && zeroAt < 0) {
      zeroAt = t;
      EXPECT_EQ(r.safety, SafetyReason::Stale);
    }
    if (zeroAt >= 0) {
      EXPECT_EQ(r.forceMagnitudeN, 0.0);
    }
  }
  ASSERT_GE(zeroAt, 0);
  EXPECT_LE(zeroAt - lastFresh, 5 * kMs);
  EXPECT_EQ(rig.device->lastForce(), glm::dvec3(0.0));
  // Fresh data again: the force comes back.
  rig.device->setStalled(false);
  TickRecord r;
  for (int i = 0; i < 10; ++i)
    r = rig.at(t += kMs, {0, 0, -0.003});
  EXPECT_GT(r.forceMagnitudeN, 0.1);
}

TEST(ServoLoop, NanPositionGivesZeroForce) {
  WallRig rig;
  std::int64_t t = rig.pressTo(-0.003, kMs);
  for (int i = 0; i < 20; ++i)
    rig.at(t += kMs, {0, 0, -0.003});
  const TickRecord& r = rig.at(t += kMs, {0, std::nan(""), -0.003});
  EXPECT_EQ(r.forceN, glm::dvec3(0.0));
  EXPECT_EQ(r.safety, SafetyReason::NotFinite);
  EXPECT_EQ(rig.device->lastForce(), glm::dvec3(0.0));
}

TEST(ServoLoop, LostDeviceGivesZeroForce) {
  WallRig rig;
  std::int64_t t = rig.pressTo(-0.003, kMs);
  for (int i = 0; i < 20; ++i)
    rig.at(t += kMs, {0, 0, -0.003});
  ASSERT_GT(rig.device->lastForce().z, 0.1);
  rig.device->setConnected(false);
  const std::uint64_t writes = rig.device->writes();
  for (int i = 0; i < 5; ++i) {
    const TickRecord& r = rig.at(t += kMs, {0, 0, -0.003});
    EXPECT_EQ(r.forceN, glm::dvec3(0.0));
    EXPECT_EQ(r.safety, SafetyReason::DeviceLost);
  }
  EXPECT_EQ(rig.device->writes(), writes);  // nothing reached a device that is gone
}

TEST(ServoLoop, RampsForceInAtStart) {
  WallRig rig(0.5);
  std::int64_t t = rig.pressTo(-0.003, 0);
  TickRecord r;
  while (t < 250 * kMs)
    r = rig.at(t += kMs, {0, 0, -0.003});
  const double half = r.forceMagnitudeN;
  EXPECT_EQ(r.safety, SafetyReason::Ramp);
  for (int i = 0; i < 300; ++i)
    r = rig.at(t += kMs, {0, 0, -0.003});
  EXPECT_NEAR(half, 0.5 * r.forceMagnitudeN, 0.01 * r.forceMagnitudeN);
}

TEST(ServoLoop, ATickAllocatesNothing) {
  // Ticks on a thread of their own, as the servo thread runs them; operator new is counted
  // per thread by this test binary's replacement.
  WallRig rig;
  std::uint64_t allocations = 0;
  std::thread servo([&] {
    std::int64_t t = kMs;
    for (int i = 0; i < 100; ++i)
      rig.at(t += kMs, {0, 0, 0.001});  // warm up
    const std::uint64_t before = hes_test::allocationsOnThisThread();
    for (int i = 0; i < 20000; ++i) {
      const double z = 0.004 * std::sin(i * 0.01) - 0.001;
      rig.at(t += kMs, {0.01 * std::cos(i * 0.003), 0, z});
    }
    allocations = hes_test::allocationsOnThisThread() - before;
  });
  servo.join();
  EXPECT_EQ(allocations, 0u);
  // The counter works: this thread's allocations are seen.
  const std::uint64_t before = hes_test::allocationsOnThisThread();
  escape = new int(3);  // through a volatile global, so the pair cannot be elided
  delete escape;
  EXPECT_EQ(hes_test::allocationsOnThisThread() - before, 1u);
}

TEST(ServoLoop, ThreadRunsAtAboutOneKilohertzAndStopsCleanly) {
  auto device = ScriptedDevice::create();
  std::string error;
  ASSERT_TRUE(device->open("sim", error)) << error;
  std::vector<Waypoint> script;
  ScriptedDevice::appendPoke(script, {0, 0, 0.05}, {0, 0, 1}, 0.01, 0.004, 0.1, 0.05);
  device->setScript(script);
  ServoConfig config;
  ServoLoop loop(device, config);
  loop.setScene(std::make_unique<HapticScene>(hes_test::hapticScene(hes_test::icosphere(50.0, 3))));
  ASSERT_TRUE(loop.start(error)) << error;
  EXPECT_TRUE(loop.running());
  EXPECT_FALSE(loop.schedulingReport().empty());
  EXPECT_NE(loop.schedulingReport(), "not started");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  loop.stop();
  EXPECT_FALSE(loop.running());
  const std::uint64_t ticks = loop.ticks();
  EXPECT_GT(ticks, 150u);  // a shared machine: loose bounds
  EXPECT_LT(ticks, 400u);
  EXPECT_EQ(device->lastForce(), glm::dvec3(0.0));  // stop() leaves the device at zero
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(loop.ticks(), ticks);
  TickRecord r;
  std::size_t records = 0;
  bool contact = false;
  while (loop.telemetry().pop(r)) {
    ++records;
    contact |= r.contact;
  }
  EXPECT_EQ(records, ticks);
  EXPECT_TRUE(contact);
}

TEST(ServoLoop, SnapshotSwapUnderLoad) {
  auto device = ScriptedDevice::create();
  std::vector<Waypoint> script;
  for (int i = 0; i < 20; ++i)
    ScriptedDevice::appendPoke(script, {0, 0, 0.05}, {0, 0, 1}, 0.005, 0.004, 0.1, 0.0);
  device->setScript(script);
  ServoConfig config;
  config.realtimePriority = false;
  ServoLoop loop(device, config);
  std::string error;
  ASSERT_TRUE(loop.start(error)) << error;
  const HapticScene small = hes_test::hapticScene(hes_test::icosphere(50.0, 2));
  const HapticScene large = hes_test::hapticScene(hes_test::icosphere(50.0, 4));
  const auto begin = std::chrono::steady_clock::now();
  int swaps = 0;
  while (std::chrono::steady_clock::now() - begin < std::chrono::milliseconds(400)) {
    loop.setScene(std::make_unique<HapticScene>(swaps % 2 ? small : large));
    ++swaps;
    TickRecord r;
    while (loop.telemetry().pop(r))
      ASSERT_TRUE(std::isfinite(r.forceMagnitudeN));
  }
  EXPECT_EQ(loop.sceneEpoch(), std::uint64_t(swaps));
  EXPECT_GT(swaps, 20);
  loop.setScene(nullptr);
  loop.stop();
  EXPECT_GT(loop.ticks(), 100u);
}

TEST(ServoLoop, ArmsTheDevicesOwnWatchdog) {
  auto device = ScriptedDevice::create();
  DeviceSpec spec = device->spec();
  spec.hasWatchdog = true;
  device->setSpec(spec);
  ServoConfig config;
  config.realtimePriority = false;
  config.deviceWatchdogMs = 15;
  ServoLoop loop(device, config);
  std::string error;
  ASSERT_TRUE(loop.start(error)) << error;
  loop.stop();
  EXPECT_EQ(device->watchdogMs(), 15);
  auto plain = ScriptedDevice::create();  // no watchdog: nothing armed
  ServoLoop other(plain, config);
  ASSERT_TRUE(other.start(error)) << error;
  other.stop();
  EXPECT_EQ(plain->watchdogMs(), 0);
}

TEST(ServoLoop, DeviceAndSceneScale) {
  auto device = ScriptedDevice::create();
  ServoConfig config;
  config.sceneOrigin = {100, 200, 300};
  config.workspaceScale = 2.0;
  ServoLoop loop(device, config);
  const glm::dvec3 s = loop.deviceToScene({0.01, 0, -0.005});
  EXPECT_NEAR(s.x, 120.0, 1e-9);  // 1 cm of hand = 2 cm of scene = 20 mm
  EXPECT_NEAR(s.z, 290.0, 1e-9);
  const glm::dvec3 back = loop.sceneToDevice(s);
  EXPECT_NEAR(back.x, 0.01, 1e-12);
  EXPECT_NEAR(back.z, -0.005, 1e-12);
}
