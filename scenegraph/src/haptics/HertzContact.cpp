#include "sg/haptics/HertzContact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sg::haptics {

HertzContact::HertzContact(const HertzParameters& parameters) : p_(parameters) {
  k_ = 4.0 / 3.0 * effectiveModulusPa(p_.youngsModulusKPa, p_.poissonRatio) *
       std::sqrt(std::max(p_.tipRadiusM, 0.0));
  // dF/dd = 1.5 k sqrt(d) reaches the cap at d = (kmax / 1.5 k)^2.
  if (k_ > 0.0 && p_.maxStiffnessNPerM > 0.0) {
    const double s = p_.maxStiffnessNPerM / (1.5 * k_);
    capDepth_ = s * s;
    capForce_ = k_ * std::pow(capDepth_, 1.5);
  } else {
    capDepth_ = std::numeric_limits<double>::infinity();
  }
}

HertzParameters HertzContact::parametersFor(const TissueMaterial& material, double tipRadiusM) {
  HertzParameters p;
  p.youngsModulusKPa = material.youngsModulusKPa;
  p.poissonRatio = material.poissonRatio;
  p.damping = material.damping;
  p.tipRadiusM = tipRadiusM;
  return p;
}

double HertzContact::hertzForce(double youngsModulusKPa, double poissonRatio, double tipRadiusM,
                                double depthM) {
  if (!(depthM > 0.0)) return 0.0;
  return 4.0 / 3.0 * effectiveModulusPa(youngsModulusKPa, poissonRatio) * std::sqrt(tipRadiusM) *
         std::pow(depthM, 1.5);
}

double HertzContact::elasticForce(double d) const {
  if (!(d > 0.0)) return 0.0;
  if (d <= capDepth_) return k_ * d * std::sqrt(d);
  return capForce_ + p_.maxStiffnessNPerM * (d - capDepth_);
}

double HertzContact::stiffness(double d) const {
  if (!(d > 0.0)) return 0.0;
  if (d <= capDepth_) return 1.5 * k_ * std::sqrt(d);
  return p_.maxStiffnessNPerM;
}

double HertzContact::dampingCoefficient(double d) const {
  if (!(d > 0.0)) return 0.0;
  double b = 1.5 * p_.damping * elasticForce(d);
  // A sampled spring gains energy each tick it is held (zero-order hold); damping of K T keeps
  // the wall passive, with margin over Colgate's K T / 2.
  b = std::max(b, stiffness(d) * p_.periodS);
  return std::min(b, p_.maxDampingNsPerM);
}

double HertzContact::force(double d, double rate) const {
  if (!(d > 0.0)) return 0.0;
  const double f = elasticForce(d) + dampingCoefficient(d) * (std::isfinite(rate) ? rate : 0.0);
  return std::max(f, 0.0);
}

}  // namespace sg::haptics
