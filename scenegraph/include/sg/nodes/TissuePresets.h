#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sg/nodes/TissueMaterial.h"

namespace sg {

// Liver stiffness by fibrosis stage, as transient elastography (FibroScan) reports it: the
// Young's modulus of each stage's typical value, in kPa.
struct TissuePreset {
  std::string name;         // "F0", "F2", "F3", "F4", "F4+"
  std::string description;  // for listings and the viewer
  double youngsModulusKPa;
};

const std::vector<TissuePreset>& tissuePresets();
// The preset of that name (case-insensitive; "healthy" and "cirrhosis" are accepted too).
std::optional<TissuePreset> findTissuePreset(std::string_view name);
// A material of this stiffness with the default Poisson ratio and damping.
TissueMaterial tissueMaterial(double youngsModulusKPa);
// MR elastography reports the shear modulus G; soft tissue is nearly incompressible, so E = 3 G.
inline double youngsModulusFromShearKPa(double shearKPa) {
  return 3.0 * shearKPa;
}

}  // namespace sg
