#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>

namespace hes::hid {

// Geometry of a WoodenHaptics-style 3-DOF arm: a base (body A) turning about the vertical axis,
// a proximal arm (body B, length Lb) and a distal arm (body C, length Lc) in the vertical plane,
// each driven by a motor through a capstan (cable) drive; the distal arm is driven from the base
// through a parallel linkage, so its angle is absolute, not relative to B. Defaults are the
// published WoodenHaptics configuration (Forsslund et al., TEI 2015, and the configuration its
// open-source driver ships): override them for other builds.
//
// Arm frame: X toward the user, Y to the right, Z up, origin at the base's axis on the table.
// Encoder counts are zero in the home pose (arm B vertical, arm C horizontal, pointing at the
// user), where the firmware is started.
struct ArmGeometry {
  double baseHeightM = 0.080;                                   // La: table to the shoulder axis
  double proximalLengthM = 0.205;                               // Lb
  double distalLengthM = 0.245;                                 // Lc
  std::array<double, 3> capstanDiameterM{0.010, 0.010, 0.010};  // on the motor shafts
  std::array<double, 3> bodyDiameterM{0.160, 0.120, 0.120};     // the driven drums
  std::array<int, 3> encoderSign{1, -1, 1};          // how each motor's counts turn its body
  double countsPerRevolution = 2000.0;               // quadrature counts per motor revolution
  double torqueConstantNmPerA = 0.0259;              // per motor
  double maxCurrentA = 3.0;                          // the amplifiers' limit
  glm::dvec3 workspaceOriginM{0.220, 0.000, 0.080};  // arm frame: the centre of the workspace
  double workspaceRadiusM = 0.100;

  // Gear ratio of axis i (body turns per motor turn, inverted): body/capstan diameters.
  double gearRatio(int axis) const { return bodyDiameterM[axis] / capstanDiameterM[axis]; }
};

// Joint angles (radians) of bodies A, B, C from encoder counts: theta = sign * 2 pi counts /
// (cpr * gear).
glm::dvec3 jointAngles(const ArmGeometry& arm, const std::array<double, 3>& counts);

// Tip position in the HES device frame (x right, y up, z toward the user, metres, origin at the
// workspace centre).
glm::dvec3 forwardKinematics(const ArmGeometry& arm, const std::array<double, 3>& counts);

// Encoder counts (not rounded) that put the tip at `positionM` (device frame), with the elbow
// up; false where the point is out of reach.
bool inverseKinematics(const ArmGeometry& arm, const glm::dvec3& positionM,
                       std::array<double, 3>& counts);

// Motor torques (N m, on the motor shafts, positive along positive counts) that give the
// Cartesian force `forceN` (device frame) at the tip: tau = J^T F through the capstan gearing.
glm::dvec3 motorTorques(const ArmGeometry& arm, const std::array<double, 3>& counts,
                        const glm::dvec3& forceN);

// The same as motor currents in mA, each clamped to the amplifiers' limit and rounded.
std::array<std::int16_t, 3> motorCurrentsMa(const ArmGeometry& arm,
                                            const std::array<double, 3>& counts,
                                            const glm::dvec3& forceN);

}  // namespace hes::hid
