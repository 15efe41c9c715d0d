#include "sg/haptics/ScriptedDevice.h"

#include <algorithm>
#include <chrono>

namespace sg::haptics {

namespace {
std::int64_t steadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

ScriptedDevice::ScriptedDevice() {
  spec_.name = "sim";
  spec_.degreesOfFreedom = 3;
  spec_.maxContinuousForceN = 3.0;
  spec_.maxPeakForceN = 8.0;
  spec_.maxStiffnessNPerM = 1000.0;
  spec_.maxDampingNsPerM = 5.0;
  spec_.workspaceHalfExtentM = glm::dvec3(0.1);
  for (auto& t : target_)
    t.store(0.0);
  for (auto& f : force_)
    f.store(0.0);
  startNs_ = steadyNs();
}

bool ScriptedDevice::open(const std::string& uri, std::string& error) {
  if (uri != "sim" && uri.rfind("sim:", 0) != 0) {
    error = "the sim device opens 'sim', not '" + uri + "'";
    return false;
  }
  startNs_ = nowNs();
  connected_.store(true);
  haveLast_ = false;
  return true;
}

void ScriptedDevice::close() {
  for (auto& f : force_)
    f.store(0.0);
}

std::vector<DeviceInfo> ScriptedDevice::enumerate() {
  return {{"sim", "simulated 3-DOF device (scripted trajectories, or the mouse in hes-view)"}};
}

std::int64_t ScriptedDevice::nowNs() const {
  return manualClock_.load(std::memory_order_acquire) ? manualNowNs_.load(std::memory_order_acquire)
                                                      : steadyNs();
}

void ScriptedDevice::setScript(std::vector<Waypoint> script) {
  std::stable_sort(script.begin(), script.end(),
                   [](const Waypoint& a, const Waypoint& b) { return a.timeS < b.timeS; });
  script_ = std::move(script);
  startNs_ = nowNs();
  haveLast_ = false;
  followScript();
}

glm::dvec3 ScriptedDevice::scriptPosition(double t) const {
  if (script_.empty()) return glm::dvec3(0.0);
  if (t <= script_.front().timeS) return script_.front().positionM;
  if (t >= script_.back().timeS) return script_.back().positionM;
  // Binary search: no allocation, O(log n) per read.
  auto it = std::upper_bound(script_.begin(), script_.end(), t,
                             [](double v, const Waypoint& w) { return v < w.timeS; });
  const Waypoint& b = *it;
  const Waypoint& a = *(it - 1);
  const double span = b.timeS - a.timeS;
  const double s = span > 0.0 ? (t - a.timeS) / span : 1.0;
  return a.positionM + (b.positionM - a.positionM) * s;
}

void ScriptedDevice::setTargetPosition(const glm::dvec3& p) {
  for (int i = 0; i < 3; ++i)
    target_[i].store(p[i], std::memory_order_relaxed);
  useTarget_.store(true, std::memory_order_release);
}

DeviceState ScriptedDevice::read() {
  DeviceState state;
  if (!connected() || stalled_.load(std::memory_order_acquire)) return state;
  const std::int64_t now = nowNs();
  if (useTarget_.load(std::memory_order_acquire)) {
    for (int i = 0; i < 3; ++i)
      state.positionM[i] = target_[i].load(std::memory_order_relaxed);
  } else {
    state.positionM = scriptPosition(double(now - startNs_) * 1e-9);
  }
  if (haveLast_ && now > lastReadNs_)
    state.velocityMPerS = (state.positionM - lastPosition_) / (double(now - lastReadNs_) * 1e-9);
  lastPosition_ = state.positionM;
  lastReadNs_ = now;
  haveLast_ = true;
  state.timestampNs = now;
  state.valid = true;
  return state;
}

bool ScriptedDevice::write(const glm::dvec3& f) {
  if (!connected()) return false;
  for (int i = 0; i < 3; ++i)
    force_[i].store(f[i], std::memory_order_relaxed);
  writes_.fetch_add(1, std::memory_order_relaxed);
  return true;
}

glm::dvec3 ScriptedDevice::lastForce() const {
  return {force_[0].load(std::memory_order_relaxed), force_[1].load(std::memory_order_relaxed),
          force_[2].load(std::memory_order_relaxed)};
}

void ScriptedDevice::appendMove(std::vector<Waypoint>& script, const glm::dvec3& to, double speed) {
  if (script.empty()) {
    script.push_back({0.0, to});
    return;
  }
  const Waypoint& last = script.back();
  const double distance = glm::length(to - last.positionM);
  script.push_back({last.timeS + (speed > 0.0 ? distance / speed : 0.0), to});
}

void ScriptedDevice::appendPoke(std::vector<Waypoint>& script, const glm::dvec3& surface,
                                const glm::dvec3& outward, double approach, double depth,
                                double speed, double hold) {
  const glm::dvec3 n = glm::normalize(outward);
  const glm::dvec3 start = surface + n * approach;
  const glm::dvec3 bottom = surface - n * depth;
  appendMove(script, start, speed);
  appendMove(script, bottom, speed);
  script.push_back({script.back().timeS + hold, bottom});
  appendMove(script, start, speed);
}

}  // namespace sg::haptics
