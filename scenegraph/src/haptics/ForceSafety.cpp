#include "sg/haptics/ForceSafety.h"

#include <algorithm>
#include <cmath>

namespace sg::haptics {

const char* safetyReasonName(SafetyReason reason) {
  switch (reason) {
    case SafetyReason::None:
      return "none";
    case SafetyReason::Ramp:
      return "ramp";
    case SafetyReason::SlewLimited:
      return "slew";
    case SafetyReason::Clamped:
      return "clamped";
    case SafetyReason::Overrun:
      return "overrun";
    case SafetyReason::Stale:
      return "stale";
    case SafetyReason::NotFinite:
      return "not-finite";
    case SafetyReason::DeviceLost:
      return "device-lost";
  }
  return "unknown";
}

ForceSafety::ForceSafety(const DeviceSpec& spec, const SafetyLimits& limits)
    : limits_(limits),
      maxForce_(std::max(0.0, std::min(spec.maxContinuousForceN, limits.applicationMaxForceN))) {
  if (!std::isfinite(maxForce_)) maxForce_ = 0.0;
}

void ForceSafety::start(std::int64_t nowNs) {
  startNs_ = lastNs_ = nowNs;
  started_ = true;
  lost_ = false;
  last_ = glm::dvec3(0.0);
}

SafetyOutput ForceSafety::zero(SafetyReason reason, std::int64_t nowNs) {
  last_ = glm::dvec3(0.0);
  lastNs_ = nowNs;
  return {glm::dvec3(0.0), reason};
}

SafetyOutput ForceSafety::apply(const SafetyInput& in) {
  if (!started_) start(in.nowNs);
  const std::int64_t periodNs = in.nowNs - lastNs_;
  if (lost_ || !in.connected) {
    lost_ = true;
    return zero(SafetyReason::DeviceLost, in.nowNs);
  }
  const glm::dvec3 f = in.forceN;
  if (!in.inputsFinite || !std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.z))
    return zero(SafetyReason::NotFinite, in.nowNs);
  if (!in.stateEverValid || in.nowNs - in.stateTimestampNs >= limits_.staleAfterNs)
    return zero(SafetyReason::Stale, in.nowNs);
  if (periodNs > limits_.overrunAfterNs) return zero(SafetyReason::Overrun, in.nowNs);

  SafetyReason reason = SafetyReason::None;
  glm::dvec3 out = f;
  const double elapsed = double(in.nowNs - startNs_) * 1e-9;
  if (limits_.rampSeconds > 0.0 && elapsed < limits_.rampSeconds) {
    out *= std::max(0.0, elapsed / limits_.rampSeconds);
    if (glm::dot(f, f) > 0.0) reason = SafetyReason::Ramp;
  }
  const double magnitude = glm::length(out);
  if (magnitude > maxForce_) {
    out *= maxForce_ / magnitude;
    reason = std::max(reason, SafetyReason::Clamped);
  }
  const double maxStep = limits_.slewRateNPerS * double(std::max<std::int64_t>(periodNs, 0)) * 1e-9;
  const glm::dvec3 step = out - last_;
  const double stepLength = glm::length(step);
  if (stepLength > maxStep) {
    out = last_ + step * (maxStep / stepLength);
    reason = std::max(reason, SafetyReason::SlewLimited);
  }
  last_ = out;
  lastNs_ = in.nowNs;
  return {out, reason};
}

}  // namespace sg::haptics
