#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>

#include "sg/haptics/ForceSafety.h"

namespace sg::haptics {

// One servo tick as the viewer and the bench see it.
struct TickRecord {
  std::int64_t timeNs = 0;     // when the tick began (steady clock)
  std::int64_t periodNs = 0;   // since the previous tick began
  std::int64_t computeNs = 0;  // read, proxy, force, safety, write
  glm::dvec3 forceN{0.0};      // as sent to the device
  double forceMagnitudeN = 0.0;
  double penetrationM = 0.0;
  glm::dvec3 proxy{0.0};  // scene units
  glm::dvec3 tip{0.0};    // scene units
  bool contact = false;
  SafetyReason safety = SafetyReason::None;
};

// Lock-free single-producer (the servo thread) single-consumer (the viewer) ring of fixed
// capacity, allocated once at construction. A full ring drops the new record and counts it,
// so the producer never waits.
class TelemetryRing {
 public:
  explicit TelemetryRing(std::size_t capacity = 16384);
  TelemetryRing(const TelemetryRing&) = delete;
  TelemetryRing& operator=(const TelemetryRing&) = delete;

  bool push(const TickRecord& record);  // producer only
  bool pop(TickRecord& record);         // consumer only
  std::size_t capacity() const { return capacity_; }
  std::size_t size() const;
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  std::size_t capacity_;
  std::unique_ptr<TickRecord[]> slots_;
  // Apart, so that the two threads do not share a cache line.
  alignas(64) std::atomic<std::size_t> head_{0};  // next to write
  alignas(64) std::atomic<std::size_t> tail_{0};  // next to read
  alignas(64) std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace sg::haptics
