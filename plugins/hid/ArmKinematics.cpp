#include "ArmKinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hes::hid {

namespace {

constexpr double kPi = std::numbers::pi;

// Device frame (x right, y up, z toward the user) from the arm frame (X toward the user,
// Y right, Z up), and back.
glm::dvec3 toDevice(const glm::dvec3& arm) {
  return {arm.y, arm.z, arm.x};
}
glm::dvec3 toArm(const glm::dvec3& device) {
  return {device.z, device.x, device.y};
}

// The angles the geometry uses: base tA, proximal tB from vertical, distal tC with the arm
// horizontal at tC = pi/2 (so tC = pi/2 - thetaC).
struct Pose {
  double tA, tB, tC;
};

Pose pose(const ArmGeometry& arm, const std::array<double, 3>& counts) {
  const glm::dvec3 theta = jointAngles(arm, counts);
  return {theta.x, theta.y, kPi / 2.0 - theta.z};
}

}  // namespace

glm::dvec3 jointAngles(const ArmGeometry& arm, const std::array<double, 3>& counts) {
  glm::dvec3 theta;
  for (int i = 0; i < 3; ++i) {
    theta[i] =
        arm.encoderSign[i] * 2.0 * kPi * counts[i] / (arm.countsPerRevolution * arm.gearRatio(i));
  }
  return theta;
}

glm::dvec3 forwardKinematics(const ArmGeometry& arm, const std::array<double, 3>& counts) {
  const Pose p = pose(arm, counts);
  const double Lb = arm.proximalLengthM;
  const double Lc = arm.distalLengthM;
  const double reach = Lb * std::sin(p.tB) + Lc * std::sin(p.tC);
  const glm::dvec3 tip{std::cos(p.tA) * reach, std::sin(p.tA) * reach,
                       arm.baseHeightM + Lb * std::cos(p.tB) - Lc * std::cos(p.tC)};
  return toDevice(tip - arm.workspaceOriginM);
}

bool inverseKinematics(const ArmGeometry& arm, const glm::dvec3& positionM,
                       std::array<double, 3>& counts) {
  const glm::dvec3 tip = toArm(positionM) + arm.workspaceOriginM;
  const double Lb = arm.proximalLengthM;
  const double Lc = arm.distalLengthM;
  const double tA = std::atan2(tip.y, tip.x);
  const double reach = std::hypot(tip.x, tip.y);
  const double height = tip.z - arm.baseHeightM;
  const double d2 = reach * reach + height * height;
  // s = tB + tC is the angle the two arms make, from the law of cosines.
  const double cosS = (Lb * Lb + Lc * Lc - d2) / (2.0 * Lb * Lc);
  if (!(cosS >= -1.0 && cosS <= 1.0)) return false;
  const double s = std::acos(cosS);
  const double a = Lb - Lc * std::cos(s);
  const double b = Lc * std::sin(s);
  const double tB = std::atan2(reach, height) - std::atan2(b, a);
  const double tC = s - tB;
  const double theta[3] = {tA, tB, kPi / 2.0 - tC};
  for (int i = 0; i < 3; ++i) {
    counts[i] =
        theta[i] * arm.countsPerRevolution * arm.gearRatio(i) / (2.0 * kPi * arm.encoderSign[i]);
  }
  return true;
}

glm::dvec3 motorTorques(const ArmGeometry& arm, const std::array<double, 3>& counts,
                        const glm::dvec3& forceN) {
  const Pose p = pose(arm, counts);
  const double Lb = arm.proximalLengthM;
  const double Lc = arm.distalLengthM;
  const double reach = Lb * std::sin(p.tB) + Lc * std::sin(p.tC);
  const double cA = std::cos(p.tA), sA = std::sin(p.tA);
  const glm::dvec3 f = toArm(forceN);
  // Columns of the Jacobian d(tip)/d(tA, tB, tC); torque = column . force.
  const glm::dvec3 dA{-sA * reach, cA * reach, 0.0};
  const glm::dvec3 dB{Lb * cA * std::cos(p.tB), Lb * sA * std::cos(p.tB), -Lb * std::sin(p.tB)};
  const glm::dvec3 dC{Lc * cA * std::cos(p.tC), Lc * sA * std::cos(p.tC), Lc * std::sin(p.tC)};
  // tC = pi/2 - thetaC flips the distal torque; then each body's torque is geared down to its
  // motor: theta = sign * phi / gear, so tau_phi = tau_theta * sign / gear.
  const double bodyTorque[3] = {glm::dot(dA, f), glm::dot(dB, f), -glm::dot(dC, f)};
  glm::dvec3 motor;
  for (int i = 0; i < 3; ++i)
    motor[i] = bodyTorque[i] * arm.encoderSign[i] / arm.gearRatio(i);
  return motor;
}

std::array<std::int16_t, 3> motorCurrentsMa(const ArmGeometry& arm,
                                            const std::array<double, 3>& counts,
                                            const glm::dvec3& forceN) {
  const glm::dvec3 torque = motorTorques(arm, counts, forceN);
  const double limitMa = std::min(arm.maxCurrentA * 1000.0, 32767.0);
  std::array<std::int16_t, 3> currents{};
  for (int i = 0; i < 3; ++i) {
    double ma = torque[i] / arm.torqueConstantNmPerA * 1000.0;
    if (!std::isfinite(ma)) ma = 0.0;
    currents[i] = static_cast<std::int16_t>(std::lround(std::clamp(ma, -limitMa, limitMa)));
  }
  return currents;
}

}  // namespace hes::hid
