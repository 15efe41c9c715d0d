#include "sg/haptics/ServoLoop.h"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "sg/haptics/HertzContact.h"

namespace sg::haptics {

namespace {

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

timespec toTimespec(std::int64_t ns) {
  timespec t;
  t.tv_sec = time_t(ns / 1'000'000'000);
  t.tv_nsec = long(ns % 1'000'000'000);
  return t;
}

}  // namespace

std::int64_t ServoLoop::monotonicNs() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return std::int64_t(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

ServoLoop::ServoLoop(ref_ptr<HapticDevice> device, const ServoConfig& config)
    : device_(std::move(device)),
      config_(config),
      spec_(device_ ? device_->spec() : DeviceSpec{}),
      safety_(spec_, config.safety),
      proxy_(config.proxyOffset),
      telemetry_(config.telemetryCapacity) {}

ServoLoop::~ServoLoop() {
  stop();
  delete scene_.exchange(nullptr);
}

glm::dvec3 ServoLoop::deviceToScene(const glm::dvec3& m) const {
  return config_.sceneOrigin + m * (config_.workspaceScale / config_.metresPerSceneUnit);
}

glm::dvec3 ServoLoop::sceneToDevice(const glm::dvec3& s) const {
  return (s - config_.sceneOrigin) * (config_.metresPerSceneUnit / config_.workspaceScale);
}

void ServoLoop::setMaterial(const TissueMaterial& material) {
  overridePoisson_.store(material.poissonRatio, std::memory_order_relaxed);
  overrideDamping_.store(material.damping, std::memory_order_relaxed);
  overrideYoungsKPa_.store(std::max(0.0, material.youngsModulusKPa), std::memory_order_release);
}

void ServoLoop::clearMaterial() {
  overrideYoungsKPa_.store(-1.0, std::memory_order_release);
}

void ServoLoop::setScene(std::unique_ptr<const HapticScene> scene) {
  std::lock_guard<std::mutex> lock(setterMutex_);
  const HapticScene* old = scene_.exchange(scene.release(), std::memory_order_acq_rel);
  const std::uint64_t epoch = epoch_.fetch_add(1, std::memory_order_acq_rel) + 1;
  // A tick that read the old pointer read an older epoch; once a tick acknowledges this one, no
  // tick holds the old snapshot any more.
  while (running() && acknowledged_.load(std::memory_order_acquire) < epoch) {
    timespec pause = toTimespec(100'000);
    nanosleep(&pause, nullptr);
  }
  delete old;
}

const TickRecord& ServoLoop::tick(std::int64_t now) {
  const std::int64_t computeStart = monotonicNs();
  if (!begun_) {
    begun_ = true;
    lastTickNs_ = now;
    safety_.start(now);
  }
  TickRecord& r = record_;
  r = TickRecord{};
  r.timeNs = now;
  r.periodNs = now - lastTickNs_;
  lastTickNs_ = now;

  const std::uint64_t epoch = epoch_.load(std::memory_order_acquire);
  const HapticScene* scene = scene_.load(std::memory_order_acquire);

  const DeviceState state = device_ ? device_->read() : DeviceState{};
  if (state.valid) {
    lastState_ = state;
    everValid_ = true;
  }
  const bool inputsFinite = finite(lastState_.positionM);
  const glm::dvec3 tip = deviceToScene(lastState_.positionM);
  glm::dvec3 force(0.0);
  if (inputsFinite && everValid_) {
    if (epoch != proxyEpoch_) {
      // A new snapshot (or the first tick): the proxy starts at the tip. If the tip is inside
      // the new surface the proxy is too, and there is no force until the tip leaves it:
      // never a jump.
      proxy_.reset(tip);
      proxyEpoch_ = epoch;
      lastDepthM_ = 0.0;
    }
    if (scene && !scene->empty()) {
      const ProxyState& p = proxy_.update(scene->bvh(), tip);
      if (p.contact) {
        TissueMaterial material = scene->materialOf(p.triangle);
        if (const double e = overrideYoungsKPa_.load(std::memory_order_acquire); e >= 0.0) {
          material.youngsModulusKPa = e;
          material.poissonRatio = overridePoisson_.load(std::memory_order_relaxed);
          material.damping = overrideDamping_.load(std::memory_order_relaxed);
        }
        HertzParameters hp = HertzContact::parametersFor(material, config_.tipRadiusM);
        hp.maxStiffnessNPerM = spec_.maxStiffnessNPerM / config_.workspaceScale;
        hp.maxDampingNsPerM = spec_.maxDampingNsPerM / config_.workspaceScale;
        hp.periodS = 1.0 / config_.rateHz;
        const HertzContact contact(hp);
        const double depth = p.penetration * config_.metresPerSceneUnit;
        const double dt = r.periodNs > 0 ? double(r.periodNs) * 1e-9 : hp.periodS;
        const double rate = (depth - lastDepthM_) / dt;
        force = p.normal * contact.force(depth, rate);
        lastDepthM_ = depth;
        r.penetrationM = depth;
        r.contact = true;
      } else {
        lastDepthM_ = 0.0;
      }
    } else {
      proxy_.reset(tip);
    }
  }
  SafetyInput in;
  in.forceN = force;
  in.nowNs = now;
  in.stateTimestampNs = lastState_.timestampNs;
  in.stateEverValid = everValid_;
  in.inputsFinite = inputsFinite;
  in.connected = device_ && device_->connected();
  SafetyOutput out = safety_.apply(in);
  if (device_ && !device_->write(out.forceN)) {
    safety_.markDeviceLost();
    out = {glm::dvec3(0.0), SafetyReason::DeviceLost};
  }
  acknowledged_.store(epoch, std::memory_order_release);

  r.forceN = out.forceN;
  r.forceMagnitudeN = glm::length(out.forceN);
  r.safety = out.reason;
  r.proxy = proxy_.state().proxy;
  r.tip = tip;
  r.computeNs = monotonicNs() - computeStart;
  telemetry_.push(r);
  ticks_.fetch_add(1, std::memory_order_relaxed);
  return r;
}

bool ServoLoop::start(std::string& error) {
  if (running()) return true;
  if (!device_) {
    error = "no device";
    return false;
  }
  if (spec_.hasWatchdog) device_->setWatchdog(config_.deviceWatchdogMs);
  stopRequested_.store(false);
  threadReady_.store(false);
  begun_ = false;
  try {
    thread_ = std::thread([this] { run(); });
  } catch (const std::exception& e) {
    error = std::string("could not start the servo thread: ") + e.what();
    return false;
  }
  running_.store(true, std::memory_order_release);
  while (!threadReady_.load(std::memory_order_acquire))
    std::this_thread::yield();
  return true;
}

void ServoLoop::stop() {
  if (!thread_.joinable()) return;
  stopRequested_.store(true, std::memory_order_release);
  thread_.join();
  running_.store(false, std::memory_order_release);
  // Anything waiting in setScene() sees running() false and frees its snapshot.
}

void ServoLoop::run() {
  if (config_.realtimePriority) {
    sched_param param{};
    param.sched_priority = config_.realtimePriorityLevel;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    realtime_ = rc == 0;
    schedulingReport_ =
        realtime_ ? "SCHED_FIFO priority " + std::to_string(param.sched_priority)
                  : std::string("SCHED_OTHER (SCHED_FIFO refused: ") + std::strerror(rc) + ")";
  } else {
    schedulingReport_ = "SCHED_OTHER (real-time priority not requested)";
  }
  threadReady_.store(true, std::memory_order_release);

  const std::int64_t period = std::int64_t(std::llround(1e9 / config_.rateHz));
  std::int64_t next = monotonicNs();
  while (!stopRequested_.load(std::memory_order_acquire)) {
    next += period;
    const timespec deadline = toTimespec(next);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
    }
    const std::int64_t now = monotonicNs();
    // Far behind (the machine stalled us): start afresh rather than tick in a burst.
    if (now - next > 10 * period) next = now;
    tick(now);
  }
  if (device_) device_->write(glm::dvec3(0.0));
}

}  // namespace sg::haptics
