#pragma once

#include <atomic>
#include <cstdint>

#include "sg/haptics/HapticDevice.h"

namespace hesexample {

// A device that moves its tip on a circle (see CMakeLists.txt). open() and close() run on the
// caller's thread; read() and write() run on the servo thread once a millisecond, so they only
// compute and touch atomics: no allocation, no lock, no I/O.
class CircleDevice : public sg::haptics::HapticDevice {
 public:
  sg::haptics::DeviceSpec spec() const override;
  bool open(const std::string& uri, std::string& error) override;
  void close() override;
  sg::haptics::DeviceState read() override;
  bool write(const glm::dvec3& forceN) override;
  bool connected() const override { return open_.load(std::memory_order_acquire); }
  std::vector<sg::haptics::DeviceInfo> enumerate() override;

  double radiusM() const { return radiusM_; }
  double periodS() const { return periodS_; }

 private:
  double radiusM_ = 0.02;
  double periodS_ = 2.0;
  std::int64_t startNs_ = 0;
  std::atomic<bool> open_{false};
};

}  // namespace hesexample
