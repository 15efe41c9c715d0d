#include <gtest/gtest.h>

#include <cmath>

#include "sg/haptics/ForceSafety.h"

using namespace sg::haptics;

namespace {

constexpr std::int64_t kMs = 1'000'000;

DeviceSpec spec(double maxForce) {
  DeviceSpec s;
  s.maxContinuousForceN = maxForce;
  return s;
}

SafetyLimits noRampNoSlew(double cap) {
  SafetyLimits l;
  l.applicationMaxForceN = cap;
  l.rampSeconds = 0.0;
  l.slewRateNPerS = 1e12;
  return l;
}

SafetyInput fresh(const glm::dvec3& f, std::int64_t now) {
  SafetyInput in;
  in.forceN = f;
  in.nowNs = now;
  in.stateTimestampNs = now;
  in.stateEverValid = true;
  return in;
}

}  // namespace

TEST(ForceSafety, ClampsToTheSmallerOfDeviceAndApplication) {
  ForceSafety a(spec(3.0), noRampNoSlew(2.0));
  a.start(0);
  SafetyOutput out = a.apply(fresh({0, 0, 10}, kMs));
  EXPECT_NEAR(glm::length(out.forceN), 2.0, 1e-12);
  EXPECT_NEAR(out.forceN.z, 2.0, 1e-12);  // direction kept
  EXPECT_EQ(out.reason, SafetyReason::Clamped);
  ForceSafety b(spec(1.5), noRampNoSlew(2.0));
  b.start(0);
  EXPECT_NEAR(glm::length(b.apply(fresh({3, 4, 0}, kMs)).forceN), 1.5, 1e-12);
  EXPECT_EQ(b.apply(fresh({0.3, 0.4, 0}, 2 * kMs)).reason, SafetyReason::None);
}

TEST(ForceSafety, SlewRateLimited) {
  SafetyLimits l = noRampNoSlew(10.0);
  l.slewRateNPerS = 100.0;  // 0.1 N a millisecond
  ForceSafety s(spec(10.0), l);
  s.start(0);
  for (int i = 1; i <= 10; ++i) {
    const SafetyOutput out = s.apply(fresh({0, 0, 2.0}, i * kMs));
    EXPECT_NEAR(out.forceN.z, 0.1 * i, 1e-9);
    EXPECT_EQ(out.reason, SafetyReason::SlewLimited);
  }
  // Down again just as slowly.
  EXPECT_NEAR(s.apply(fresh({0, 0, 0}, 11 * kMs)).forceN.z, 0.9, 1e-9);
}

TEST(ForceSafety, RampsInAtStart) {
  SafetyLimits l = noRampNoSlew(10.0);
  l.rampSeconds = 0.5;
  ForceSafety s(spec(10.0), l);
  s.start(0);
  std::int64_t t = 0;
  SafetyOutput out;
  for (; t <= 250 * kMs; t += kMs)
    out = s.apply(fresh({0, 0, 2.0}, t));
  EXPECT_NEAR(out.forceN.z, 1.0, 1e-9);  // half-way through the ramp
  EXPECT_EQ(out.reason, SafetyReason::Ramp);
  for (; t <= 600 * kMs; t += kMs)
    out = s.apply(fresh({0, 0, 2.0}, t));
  EXPECT_NEAR(out.forceN.z, 2.0, 1e-9);
  EXPECT_EQ(out.reason, SafetyReason::None);
}

TEST(ForceSafety, ZeroOnStaleState) {
  ForceSafety s(spec(3.0), noRampNoSlew(3.0));
  s.start(9 * kMs);
  SafetyInput in = fresh({0, 0, 1}, 10 * kMs);
  in.stateTimestampNs = 6 * kMs;  // 4 ms old: fine
  EXPECT_EQ(s.apply(in).forceN.z, 1.0);
  in.nowNs = 11 * kMs;  // 5 ms old: stale
  const SafetyOutput out = s.apply(in);
  EXPECT_EQ(out.forceN, glm::dvec3(0.0));
  EXPECT_EQ(out.reason, SafetyReason::Stale);
  SafetyInput never = fresh({0, 0, 1}, 12 * kMs);
  never.stateEverValid = false;
  EXPECT_EQ(s.apply(never).reason, SafetyReason::Stale);
}

TEST(ForceSafety, ZeroOnNotFinite) {
  ForceSafety s(spec(3.0), noRampNoSlew(3.0));
  s.start(0);
  for (double bad : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
    const SafetyOutput out = s.apply(fresh({0, bad, 1}, kMs));
    EXPECT_EQ(out.forceN, glm::dvec3(0.0));
    EXPECT_EQ(out.reason, SafetyReason::NotFinite);
  }
  SafetyInput in = fresh({0, 0, 1}, 2 * kMs);
  in.inputsFinite = false;
  EXPECT_EQ(s.apply(in).reason, SafetyReason::NotFinite);
}

TEST(ForceSafety, ZeroOnOverrun) {
  ForceSafety s(spec(3.0), noRampNoSlew(3.0));
  s.start(0);
  EXPECT_EQ(s.apply(fresh({0, 0, 1}, kMs)).forceN.z, 1.0);
  const SafetyOutput out = s.apply(fresh({0, 0, 1}, 5 * kMs));  // 4 ms since the last tick
  EXPECT_EQ(out.forceN, glm::dvec3(0.0));
  EXPECT_EQ(out.reason, SafetyReason::Overrun);
}

TEST(ForceSafety, LostDeviceStaysZero) {
  ForceSafety s(spec(3.0), noRampNoSlew(3.0));
  s.start(0);
  SafetyInput in = fresh({0, 0, 1}, kMs);
  in.connected = false;
  EXPECT_EQ(s.apply(in).reason, SafetyReason::DeviceLost);
  // Even if it says it is back: a lost device needs a fresh start().
  const SafetyOutput out = s.apply(fresh({0, 0, 1}, 2 * kMs));
  EXPECT_EQ(out.forceN, glm::dvec3(0.0));
  EXPECT_EQ(out.reason, SafetyReason::DeviceLost);
  s.start(3 * kMs);
  EXPECT_EQ(s.apply(fresh({0, 0, 1}, 4 * kMs)).forceN.z, 1.0);
}

TEST(ForceSafety, ReasonsHaveNames) {
  EXPECT_STREQ(safetyReasonName(SafetyReason::Stale), "stale");
  EXPECT_STREQ(safetyReasonName(SafetyReason::DeviceLost), "device-lost");
}
