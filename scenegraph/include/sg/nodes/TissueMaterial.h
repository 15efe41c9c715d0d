#pragma once

namespace sg {

// Mechanical properties of the tissue under a HapticNode. Young's modulus in kPa as transient
// elastography reports it (a healthy liver is about 5 kPa).
struct TissueMaterial {
  double youngsModulusKPa = 5.0;
  double poissonRatio = 0.49;  // soft tissue is nearly incompressible
  double damping = 0.1;        // Hunt-Crossley damping, s/m
};

}  // namespace sg
