#include "sg/haptics/TelemetryRing.h"

#include <algorithm>

namespace sg::haptics {

TelemetryRing::TelemetryRing(std::size_t capacity)
    : capacity_(std::max<std::size_t>(capacity, 2)), slots_(new TickRecord[capacity_ + 1]) {}

bool TelemetryRing::push(const TickRecord& record) {
  const std::size_t head = head_.load(std::memory_order_relaxed);
  const std::size_t next = head == capacity_ ? 0 : head + 1;
  if (next == tail_.load(std::memory_order_acquire)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  slots_[head] = record;
  head_.store(next, std::memory_order_release);
  return true;
}

bool TelemetryRing::pop(TickRecord& record) {
  const std::size_t tail = tail_.load(std::memory_order_relaxed);
  if (tail == head_.load(std::memory_order_acquire)) return false;
  record = slots_[tail];
  tail_.store(tail == capacity_ ? 0 : tail + 1, std::memory_order_release);
  return true;
}

std::size_t TelemetryRing::size() const {
  const std::size_t head = head_.load(std::memory_order_acquire);
  const std::size_t tail = tail_.load(std::memory_order_acquire);
  return head >= tail ? head - tail : head + capacity_ + 1 - tail;
}

}  // namespace sg::haptics
