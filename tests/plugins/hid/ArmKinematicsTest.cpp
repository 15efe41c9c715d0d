#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "ArmKinematics.h"

using hes::hid::ArmGeometry;

namespace {

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

std::array<double, 3> randomCounts(std::mt19937& rng, const ArmGeometry& arm) {
  // Up to +-30 degrees on each body around the home pose: inside the arm's working range.
  std::uniform_real_distribution<double> angle(-0.5, 0.5);
  std::array<double, 3> counts;
  for (int i = 0; i < 3; ++i) {
    counts[i] = angle(rng) * arm.countsPerRevolution * arm.gearRatio(i) / (2.0 * std::numbers::pi);
  }
  return counts;
}

}  // namespace

TEST(ArmKinematics, HomePoseIsArmBVerticalArmCHorizontal) {
  const ArmGeometry arm;
  // Arm frame tip (Lc, 0, La + Lb) less the workspace origin, in the device frame (x right,
  // y up, z toward the user).
  const glm::dvec3 tip = forwardKinematics(arm, {0, 0, 0});
  expectNear(tip, {0.0, 0.080 + 0.205 - 0.080, 0.245 - 0.220}, 1e-12);
}

TEST(ArmKinematics, BaseQuarterTurnSwingsTheArmToTheRight) {
  const ArmGeometry arm;
  const double quarter = 0.25 * arm.countsPerRevolution * arm.gearRatio(0);  // 8000 counts
  EXPECT_DOUBLE_EQ(quarter, 8000.0);
  const glm::dvec3 tip = forwardKinematics(arm, {quarter, 0, 0});
  expectNear(tip, {0.245, 0.205, -0.220}, 1e-12);
}

TEST(ArmKinematics, ProximalEncoderRunsAgainstItsBody) {
  const ArmGeometry arm;
  // Body B's drum turns the opposite way to its motor (encoder sign -1): positive counts tilt
  // arm B back, away from the user, and lower the tip.
  const glm::dvec3 home = forwardKinematics(arm, {0, 0, 0});
  const glm::dvec3 tilted = forwardKinematics(arm, {0, 100, 0});
  EXPECT_LT(tilted.z, home.z);
  EXPECT_LT(tilted.y, home.y);
  EXPECT_NEAR(tilted.x, 0.0, 1e-12);
}

TEST(ArmKinematics, InverseThenForwardIsIdentityOverTheWorkspace) {
  const ArmGeometry arm;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-0.1, 0.1);
  int tried = 0;
  while (tried < 2000) {
    const glm::dvec3 p{coordinate(rng), coordinate(rng), coordinate(rng)};
    if (glm::length(p) > arm.workspaceRadiusM) continue;
    ++tried;
    std::array<double, 3> counts;
    ASSERT_TRUE(inverseKinematics(arm, p, counts));
    expectNear(forwardKinematics(arm, counts), p, 1e-9);
  }
}

TEST(ArmKinematics, ForwardThenInverseRecoversTheCounts) {
  const ArmGeometry arm;
  std::mt19937 rng(11);
  for (int i = 0; i < 2000; ++i) {
    const auto counts = randomCounts(rng, arm);
    std::array<double, 3> back;
    ASSERT_TRUE(inverseKinematics(arm, forwardKinematics(arm, counts), back));
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(back[k], counts[k], 1e-6);
  }
}

TEST(ArmKinematics, OutOfReachIsRefused) {
  const ArmGeometry arm;
  std::array<double, 3> counts{};
  EXPECT_FALSE(inverseKinematics(arm, {0.0, 1.0, 0.0}, counts));
}

// Virtual work: the motor torques J^T F do the same work over a small motion of the motors as
// the force does over the tip's motion. Checks sign and magnitude of every entry, gearing
// included.
TEST(ArmKinematics, MotorTorquesMatchTheForceByVirtualWork) {
  const ArmGeometry arm;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> component(-5.0, 5.0);
  const double h = 0.5;  // counts
  for (int trial = 0; trial < 500; ++trial) {
    const auto counts = randomCounts(rng, arm);
    const glm::dvec3 force{component(rng), component(rng), component(rng)};
    const glm::dvec3 torque = motorTorques(arm, counts, force);
    for (int i = 0; i < 3; ++i) {
      auto plus = counts, minus = counts;
      plus[i] += h;
      minus[i] -= h;
      const glm::dvec3 dxPerCount =
          (forwardKinematics(arm, plus) - forwardKinematics(arm, minus)) / (2.0 * h);
      const double radiansPerCount = 2.0 * std::numbers::pi / arm.countsPerRevolution;
      EXPECT_NEAR(torque[i] * radiansPerCount, glm::dot(force, dxPerCount), 1e-9)
          << "motor " << i << " trial " << trial;
    }
  }
}

TEST(ArmKinematics, CurrentsAtHomeHaveKnownSignAndSize) {
  const ArmGeometry arm;
  // 1 N toward the user: only arm B (vertical) feels it, Lb / gear / kt = 0.205 / 12 / 0.0259 A,
  // negative because its motor runs against it.
  auto currents = motorCurrentsMa(arm, {0, 0, 0}, {0, 0, 1});
  EXPECT_EQ(currents[0], 0);
  EXPECT_EQ(currents[1], -660);
  EXPECT_EQ(currents[2], 0);
  // 1 N down: only arm C (horizontal) feels it: Lc / 12 / 0.0259 A.
  currents = motorCurrentsMa(arm, {0, 0, 0}, {0, -1, 0});
  EXPECT_EQ(currents[0], 0);
  EXPECT_EQ(currents[1], 0);
  EXPECT_EQ(currents[2], 788);
  // 1 N to the right turns the base: Lc / (0.16 / 0.01) / kt.
  currents = motorCurrentsMa(arm, {0, 0, 0}, {1, 0, 0});
  EXPECT_EQ(currents[0], 591);
  EXPECT_EQ(currents[1], 0);
  EXPECT_EQ(currents[2], 0);
}

TEST(ArmKinematics, CurrentsAreClampedAndNaNGivesZero) {
  const ArmGeometry arm;
  auto currents = motorCurrentsMa(arm, {0, 0, 0}, {0, 0, 1000});
  EXPECT_EQ(currents[1], -3000);
  currents = motorCurrentsMa(arm, {0, 0, 0}, {0, 0, -1000});
  EXPECT_EQ(currents[1], 3000);
  currents = motorCurrentsMa(arm, {0, 0, 0}, {std::nan(""), 0, 0});
  EXPECT_EQ(currents[0], 0);
}
