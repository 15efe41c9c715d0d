#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "HidTransport.h"

namespace hes::hid {

// A HID device modelled in-process for tests: subclasses are its firmware, answering the host's
// reports. Test code can unplug it at any point, make it lag (input reports reach the host only
// after a delay) or make it stop sending. Not for the servo loop of a real run: it allocates.
class EmulatedHidDevice {
 public:
  enum class EventKind { Output, SetFeature, GetFeature };
  struct Event {
    EventKind kind;
    std::vector<std::uint8_t> bytes;  // the report as the host sent it (GetFeature: the ID)
  };

  explicit EmulatedHidDevice(HidDeviceInfo info) : info_(std::move(info)) {}
  virtual ~EmulatedHidDevice() = default;

  const HidDeviceInfo& info() const { return info_; }

  // Firmware hooks.
  virtual void onOpen() {}
  virtual void onClose() {}
  // Before each host read: a streaming firmware queues its next report here.
  virtual void onHostPoll() {}
  virtual void onOutputReport(const std::uint8_t* /*report*/, std::size_t /*length*/) {}
  virtual bool onSetFeature(const std::uint8_t* /*report*/, std::size_t /*length*/) { return true; }
  // Fills the feature report buffer[0] names; returns its length, or -1 (stall).
  virtual int onGetFeature(std::uint8_t* /*buffer*/, std::size_t /*capacity*/) { return -1; }

  // Queues an input report for the host (dropped while the device is told to stop sending).
  void pushInput(std::vector<std::uint8_t> report);

  // Faults.
  void disconnect() { disconnected_ = true; }
  // Unplugs the device when the host makes its `calls`-th call from now (reads and writes alike).
  void disconnectAfter(int calls) { callsUntilDisconnect_ = calls; }
  bool disconnected() const { return disconnected_; }
  void setLag(std::chrono::nanoseconds lag) { lag_ = lag; }
  void stopSending(bool stop) { silent_ = stop; }
  bool silent() const { return silent_; }

  // Everything the host sent, in order.
  const std::vector<Event>& transcript() const { return transcript_; }
  void clearTranscript() { transcript_.clear(); }
  std::size_t pendingInputs() const { return inputs_.size(); }

 private:
  friend class EmulatedTransport;
  struct Pending {
    std::chrono::steady_clock::time_point sent;
    std::vector<std::uint8_t> bytes;
  };
  // Counts a host call; true when the device is (now) unplugged.
  bool hostCall();

  HidDeviceInfo info_;
  std::deque<Pending> inputs_;
  std::vector<Event> transcript_;
  std::chrono::nanoseconds lag_{0};
  int callsUntilDisconnect_ = -1;
  bool disconnected_ = false;
  bool silent_ = false;
};

// HidTransport over emulated devices.
class EmulatedTransport final : public HidTransport {
 public:
  void add(std::shared_ptr<EmulatedHidDevice> device) { devices_.push_back(std::move(device)); }

  std::vector<HidDeviceInfo> enumerate() override;
  bool open(std::uint16_t vendorId, std::uint16_t productId, const std::string& serial,
            std::string& error) override;
  void close() override;
  bool isOpen() const override { return open_ != nullptr; }
  int read(std::uint8_t* buffer, std::size_t capacity, int timeoutMs) override;
  int write(const std::uint8_t* report, std::size_t length) override;
  int sendFeature(const std::uint8_t* report, std::size_t length) override;
  int getFeature(std::uint8_t* buffer, std::size_t capacity) override;
  std::string lastError() const override { return lastError_; }

 private:
  bool gone();

  std::vector<std::shared_ptr<EmulatedHidDevice>> devices_;
  std::shared_ptr<EmulatedHidDevice> open_;
  std::string lastError_;
};

}  // namespace hes::hid
