#pragma once

#include "HidTransport.h"

struct hid_device_;

namespace hes::hid {

// HidTransport over hidapi (the hidraw back end on Linux).
class HidapiTransport final : public HidTransport {
 public:
  HidapiTransport();
  ~HidapiTransport() override;
  HidapiTransport(const HidapiTransport&) = delete;
  HidapiTransport& operator=(const HidapiTransport&) = delete;

  std::vector<HidDeviceInfo> enumerate() override;
  bool open(std::uint16_t vendorId, std::uint16_t productId, const std::string& serial,
            std::string& error) override;
  void close() override;
  bool isOpen() const override { return device_ != nullptr; }
  int read(std::uint8_t* buffer, std::size_t capacity, int timeoutMs) override;
  int write(const std::uint8_t* report, std::size_t length) override;
  int sendFeature(const std::uint8_t* report, std::size_t length) override;
  int getFeature(std::uint8_t* buffer, std::size_t capacity) override;
  std::string lastError() const override;

 private:
  hid_device_* device_ = nullptr;
  bool initialised_ = false;
};

}  // namespace hes::hid
