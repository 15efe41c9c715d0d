#pragma once

#include <atomic>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "sg/core/ref_ptr.h"
#include "sg/haptics/ForceSafety.h"
#include "sg/haptics/GodObjectProxy.h"
#include "sg/haptics/HapticDevice.h"
#include "sg/haptics/HapticScene.h"
#include "sg/haptics/TelemetryRing.h"

namespace sg::haptics {

// Scale: the scene is in scene units (the pipeline writes millimetres), the device in metres.
// A device position x (m) is the scene point sceneOrigin + x * workspaceScale / metresPerSceneUnit;
// with workspaceScale 1 a millimetre of hand motion is a millimetre of tissue. The tissue's
// penetration in metres is the scene penetration times metresPerSceneUnit; the device sees the
// wall workspaceScale times stiffer, so the stiffness and damping caps are divided by it.
struct ServoConfig {
  double rateHz = 1000.0;
  double tipRadiusM = 0.005;
  double metresPerSceneUnit = 0.001;
  double workspaceScale = 1.0;
  glm::dvec3 sceneOrigin{0.0};
  double proxyOffset = 1e-4;  // scene units
  SafetyLimits safety;
  bool realtimePriority = true;  // try SCHED_FIFO
  int realtimePriorityLevel = 80;
  std::size_t telemetryCapacity = 16384;
  // Armed on devices that have their own watchdog (spec().hasWatchdog) when the loop starts:
  // the device zeroes its force if the loop stops refreshing it for this long.
  int deviceWatchdogMs = 20;
};

// The 1 kHz haptic servo. Its thread sleeps to absolute deadlines (clock_nanosleep, TIMER_ABSTIME,
// CLOCK_MONOTONIC) and asks for SCHED_FIFO, reporting what it got. Each tick: read the device,
// move the god-object proxy on the current snapshot, compute the Hertz force, pass it through
// ForceSafety, write it, and push a TickRecord into the telemetry ring. A tick allocates nothing,
// takes no lock and does no I/O (tests count operator new on the ticking thread).
//
// Snapshots: setScene() publishes a new HapticScene through an atomic pointer and bumps an
// epoch; each tick acknowledges the epoch it read once it is done with the snapshot; the setter
// waits for that acknowledgement and then frees the old snapshot, outside any tick.
class ServoLoop {
 public:
  explicit ServoLoop(ref_ptr<HapticDevice> device, const ServoConfig& config = {});
  ~ServoLoop();
  ServoLoop(const ServoLoop&) = delete;
  ServoLoop& operator=(const ServoLoop&) = delete;

  // Any thread but the servo's; setters are serialised among themselves. Null clears the scene.
  void setScene(std::unique_ptr<const HapticScene> scene);

  // Any thread: every triangle's material becomes `material` (a health key), with no new
  // snapshot, so the proxy stays where it is and the force changes at the next tick (through
  // the slew limit). clearMaterial() goes back to the snapshot's own materials.
  void setMaterial(const TissueMaterial& material);
  void clearMaterial();

  // Starts the thread; false with `error` if it could not.
  bool start(std::string& error);
  void stop();  // writes a zero force and joins
  bool running() const { return running_.load(std::memory_order_acquire); }

  // One tick at `nowNs` (steady clock), on the caller's thread: tests and the bench drive the
  // loop with it when the thread is not running.
  const TickRecord& tick(std::int64_t nowNs);

  // "SCHED_FIFO priority 80", or why not; valid once start() returned.
  const std::string& schedulingReport() const { return schedulingReport_; }
  bool realtime() const { return realtime_; }

  TelemetryRing& telemetry() { return telemetry_; }
  const ServoConfig& config() const { return config_; }
  const ProxyState& proxy() const { return proxy_.state(); }
  std::uint64_t ticks() const { return ticks_.load(std::memory_order_relaxed); }
  std::uint64_t sceneEpoch() const { return epoch_.load(std::memory_order_acquire); }

  glm::dvec3 deviceToScene(const glm::dvec3& deviceM) const;
  glm::dvec3 sceneToDevice(const glm::dvec3& scene) const;

  static std::int64_t monotonicNs();

 private:
  void run();

  ref_ptr<HapticDevice> device_;
  ServoConfig config_;
  DeviceSpec spec_;
  ForceSafety safety_;
  GodObjectProxy proxy_;
  TelemetryRing telemetry_;

  std::atomic<const HapticScene*> scene_{nullptr};
  std::atomic<std::uint64_t> epoch_{0};
  std::atomic<std::uint64_t> acknowledged_{0};
  std::mutex setterMutex_;  // setters only; never taken by a tick
  // The override of setMaterial(): Young's modulus < 0 means none. Poisson ratio and damping
  // are stored before the modulus is released, and read after it is acquired.
  std::atomic<double> overrideYoungsKPa_{-1.0};
  std::atomic<double> overridePoisson_{0.49};
  std::atomic<double> overrideDamping_{0.0};

  // Servo-thread state.
  TickRecord record_;
  DeviceState lastState_;
  bool everValid_ = false;
  bool begun_ = false;
  std::int64_t lastTickNs_ = 0;
  std::uint64_t proxyEpoch_ = ~std::uint64_t(0);
  double lastDepthM_ = 0.0;
  std::atomic<std::uint64_t> ticks_{0};

  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> stopRequested_{false};
  std::atomic<bool> threadReady_{false};
  std::string schedulingReport_ = "not started";
  bool realtime_ = false;
};

}  // namespace sg::haptics
