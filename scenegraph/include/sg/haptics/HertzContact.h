#pragma once

#include "sg/nodes/TissueMaterial.h"

namespace sg::haptics {

struct HertzParameters {
  double youngsModulusKPa = 5.0;
  double poissonRatio = 0.49;
  double damping = 0.1;  // Hunt-Crossley alpha, s/m
  double tipRadiusM = 0.005;
  // The device's limits (DeviceSpec): the stiffness and damping it renders stably at the rate.
  double maxStiffnessNPerM = 1000.0;
  double maxDampingNsPerM = 5.0;
  // Servo period for the passivity floor on damping (Colgate: b > K T / 2); 0 turns it off.
  double periodS = 0.001;
};

// Force of a rigid sphere of radius R pressed a depth d into an elastic half-space (Hertz):
// F = 4/3 E* sqrt(R) d^1.5 with E* = E / (1 - nu^2), and Hunt-Crossley damping
// F = k d^1.5 (1 + 3/2 alpha v), v the penetration rate. Where the Hertz stiffness dF/dd would
// exceed what the device renders stably, the law continues as a straight line of the device's
// maximum stiffness (continuous in force and slope). The wall pushes, never pulls: F >= 0.
class HertzContact {
 public:
  explicit HertzContact(const HertzParameters& parameters);
  static HertzParameters parametersFor(const TissueMaterial& material, double tipRadiusM);

  static double effectiveModulusPa(double youngsModulusKPa, double poissonRatio) {
    return youngsModulusKPa * 1000.0 / (1.0 - poissonRatio * poissonRatio);
  }
  // The uncapped law, for comparison: 4/3 E* sqrt(R) d^1.5.
  static double hertzForce(double youngsModulusKPa, double poissonRatio, double tipRadiusM,
                           double depthM);

  // Elastic force at depth d (metres), after the stiffness cap.
  double elasticForce(double depthM) const;
  // Its slope dF/dd, never above maxStiffnessNPerM.
  double stiffness(double depthM) const;
  // The damping coefficient at depth d (N s/m).
  double dampingCoefficient(double depthM) const;
  // Elastic plus damping at depth d moving in at rateMPerS (negative: coming out); >= 0.
  double force(double depthM, double rateMPerS) const;
  // The depth past which the stiffness cap holds (infinite if never).
  double capDepthM() const { return capDepth_; }

 private:
  HertzParameters p_;
  double k_ = 0.0;  // 4/3 E* sqrt(R)
  double capDepth_ = 0.0;
  double capForce_ = 0.0;
};

}  // namespace sg::haptics
