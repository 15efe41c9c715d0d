#pragma once

#include <atomic>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "sg/core/Inherit.h"
#include "sg/haptics/HapticDevice.h"

namespace sg::haptics {

struct Waypoint {
  double timeS = 0.0;
  glm::dvec3 positionM{0.0};
};

// A simulated device: the tip follows a script of timed waypoints (straight between them,
// holding the last), or, once setTargetPosition() is called, a position set from outside (the
// viewer's mouse). Its clock is the steady clock from open() (or from setScript()), or, for
// tests that tick by hand, a manual one (setManualTimeNs). It can be made to stall (no fresh
// state), to disconnect, or to report a position, NaN included, for the safety tests.
class ScriptedDevice : public Inherit<HapticDevice, ScriptedDevice> {
 public:
  ScriptedDevice();

  DeviceSpec spec() const override { return spec_; }
  bool open(const std::string& uri, std::string& error) override;
  void close() override;
  DeviceState read() override;
  bool write(const glm::dvec3& forceN) override;
  bool connected() const override { return connected_.load(std::memory_order_acquire); }
  std::vector<DeviceInfo> enumerate() override;
  // Recorded only (set spec().hasWatchdog to have a servo loop arm it).
  void setWatchdog(int milliseconds) override { watchdogMs_.store(milliseconds); }
  int watchdogMs() const { return watchdogMs_.load(); }

  void setSpec(const DeviceSpec& spec) { spec_ = spec; }
  // Replaces the script and restarts its clock; not while a servo loop reads the device.
  void setScript(std::vector<Waypoint> script);
  const std::vector<Waypoint>& script() const { return script_; }
  double scriptDurationS() const { return script_.empty() ? 0.0 : script_.back().timeS; }
  // Where the script puts the tip at time t.
  glm::dvec3 scriptPosition(double timeS) const;

  // From any thread: the tip goes there (the script stops driving it).
  void setTargetPosition(const glm::dvec3& positionM);
  void followScript() { useTarget_.store(false, std::memory_order_release); }

  void setManualTimeNs(std::int64_t nowNs) {
    manualNowNs_.store(nowNs, std::memory_order_release);
    manualClock_.store(true, std::memory_order_release);
  }
  void setStalled(bool stalled) { stalled_.store(stalled, std::memory_order_release); }
  void setConnected(bool connected) { connected_.store(connected, std::memory_order_release); }

  glm::dvec3 lastForce() const;
  std::uint64_t writes() const { return writes_.load(std::memory_order_relaxed); }

  // Appends a poke to `script`: from `surface + approach * outward` in to `depth` below the
  // surface along -outward at `speed` m/s, a hold of `holdS`, and back out the same way.
  static void appendPoke(std::vector<Waypoint>& script, const glm::dvec3& surfaceM,
                         const glm::dvec3& outward, double approachM, double depthM,
                         double speedMPerS, double holdS);
  // Appends a straight move to `to` at `speed`.
  static void appendMove(std::vector<Waypoint>& script, const glm::dvec3& to, double speedMPerS);

 private:
  std::int64_t nowNs() const;

  DeviceSpec spec_;
  std::vector<Waypoint> script_;
  std::int64_t startNs_ = 0;
  std::atomic<bool> manualClock_{false};
  std::atomic<std::int64_t> manualNowNs_{0};
  std::atomic<bool> stalled_{false};
  std::atomic<bool> connected_{true};
  std::atomic<bool> useTarget_{false};
  std::atomic<double> target_[3];
  std::atomic<double> force_[3];
  std::atomic<std::uint64_t> writes_{0};
  std::atomic<int> watchdogMs_{0};
  glm::dvec3 lastPosition_{0.0};
  std::int64_t lastReadNs_ = 0;
  bool haveLast_ = false;
};

}  // namespace sg::haptics
