#include "EmulatedTransport.h"

#include <algorithm>
#include <cstring>

namespace hes::hid {

void EmulatedHidDevice::pushInput(std::vector<std::uint8_t> report) {
  if (silent_ || disconnected_) return;
  inputs_.push_back({std::chrono::steady_clock::now(), std::move(report)});
}

bool EmulatedHidDevice::hostCall() {
  if (callsUntilDisconnect_ > 0 && --callsUntilDisconnect_ == 0) disconnected_ = true;
  return disconnected_;
}

std::vector<HidDeviceInfo> EmulatedTransport::enumerate() {
  std::vector<HidDeviceInfo> found;
  for (const auto& device : devices_) {
    if (!device->disconnected()) found.push_back(device->info());
  }
  return found;
}

bool EmulatedTransport::open(std::uint16_t vendorId, std::uint16_t productId,
                             const std::string& serial, std::string& error) {
  close();
  for (const auto& device : devices_) {
    const HidDeviceInfo& info = device->info();
    if (device->disconnected() || info.vendorId != vendorId || info.productId != productId ||
        (!serial.empty() && info.serial != serial)) {
      continue;
    }
    open_ = device;
    open_->onOpen();
    return true;
  }
  error = "no such emulated device";
  return false;
}

void EmulatedTransport::close() {
  if (open_ != nullptr) {
    if (!open_->disconnected()) open_->onClose();
    open_.reset();
  }
}

bool EmulatedTransport::gone() {
  if (open_ == nullptr) {
    lastError_ = "device not open";
    return true;
  }
  if (open_->hostCall()) {
    lastError_ = "device disconnected";
    return true;
  }
  return false;
}

int EmulatedTransport::read(std::uint8_t* buffer, std::size_t capacity, int /*timeoutMs*/) {
  if (gone()) return -1;
  open_->onHostPoll();
  auto& inputs = open_->inputs_;
  if (inputs.empty()) return 0;
  const auto due = std::chrono::steady_clock::now() - open_->lag_;
  if (inputs.front().sent > due) return 0;
  const std::vector<std::uint8_t> report = std::move(inputs.front().bytes);
  inputs.pop_front();
  const std::size_t length = std::min(capacity, report.size());
  if (length > 0) std::memcpy(buffer, report.data(), length);
  return static_cast<int>(length);
}

int EmulatedTransport::write(const std::uint8_t* report, std::size_t length) {
  if (gone()) return -1;
  open_->transcript_.push_back(
      {EmulatedHidDevice::EventKind::Output, std::vector<std::uint8_t>(report, report + length)});
  open_->onOutputReport(report, length);
  return static_cast<int>(length);
}

int EmulatedTransport::sendFeature(const std::uint8_t* report, std::size_t length) {
  if (gone()) return -1;
  open_->transcript_.push_back({EmulatedHidDevice::EventKind::SetFeature,
                                std::vector<std::uint8_t>(report, report + length)});
  if (!open_->onSetFeature(report, length)) {
    lastError_ = "feature report refused";
    return -1;
  }
  return static_cast<int>(length);
}

int EmulatedTransport::getFeature(std::uint8_t* buffer, std::size_t capacity) {
  if (gone()) return -1;
  if (capacity == 0) return -1;
  open_->transcript_.push_back({EmulatedHidDevice::EventKind::GetFeature, {buffer[0]}});
  const int length = open_->onGetFeature(buffer, capacity);
  if (length < 0) lastError_ = "feature report stalled";
  return length;
}

}  // namespace hes::hid
