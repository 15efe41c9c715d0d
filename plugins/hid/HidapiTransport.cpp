#include "HidapiTransport.h"

#include <hidapi.h>

#include <cwchar>

namespace hes::hid {

namespace {

std::string narrow(const wchar_t* text) {
  std::string out;
  if (text == nullptr) return out;
  for (; *text != 0; ++text) {
    // Descriptor strings are nearly always ASCII; anything else becomes '?', not mojibake.
    out.push_back(*text > 0 && *text < 0x7f ? static_cast<char>(*text) : '?');
  }
  return out;
}

std::wstring widen(const std::string& text) {
  return std::wstring(text.begin(), text.end());
}

}  // namespace

HidapiTransport::HidapiTransport() {
  initialised_ = hid_init() == 0;
}

HidapiTransport::~HidapiTransport() {
  close();
  // hid_exit() is process-wide; other transports may still be alive, so it is left to exit.
}

std::vector<HidDeviceInfo> HidapiTransport::enumerate() {
  std::vector<HidDeviceInfo> found;
  if (!initialised_) return found;
  hid_device_info* list = hid_enumerate(0, 0);
  for (hid_device_info* it = list; it != nullptr; it = it->next) {
    HidDeviceInfo info;
    info.vendorId = it->vendor_id;
    info.productId = it->product_id;
    info.serial = narrow(it->serial_number);
    info.manufacturer = narrow(it->manufacturer_string);
    info.product = narrow(it->product_string);
    info.usagePage = it->usage_page;
    info.usage = it->usage;
    info.path = it->path != nullptr ? it->path : "";
    found.push_back(std::move(info));
  }
  hid_free_enumeration(list);
  return found;
}

bool HidapiTransport::open(std::uint16_t vendorId, std::uint16_t productId,
                           const std::string& serial, std::string& error) {
  close();
  if (!initialised_) {
    error = "hidapi could not be initialised";
    return false;
  }
  const std::wstring wideSerial = widen(serial);
  device_ = hid_open(vendorId, productId, serial.empty() ? nullptr : wideSerial.c_str());
  if (device_ == nullptr) {
    error = "hidapi could not open the device: " + narrow(hid_error(nullptr)) +
            " (is the hidraw node readable? see the udev rule in the README)";
    return false;
  }
  // Reads must never block the servo loop.
  hid_set_nonblocking(device_, 1);
  return true;
}

void HidapiTransport::close() {
  if (device_ != nullptr) {
    hid_close(device_);
    device_ = nullptr;
  }
}

int HidapiTransport::read(std::uint8_t* buffer, std::size_t capacity, int timeoutMs) {
  if (device_ == nullptr) return -1;
  return hid_read_timeout(device_, buffer, capacity, timeoutMs);
}

int HidapiTransport::write(const std::uint8_t* report, std::size_t length) {
  if (device_ == nullptr) return -1;
  return hid_write(device_, report, length);
}

int HidapiTransport::sendFeature(const std::uint8_t* report, std::size_t length) {
  if (device_ == nullptr) return -1;
  return hid_send_feature_report(device_, report, length);
}

int HidapiTransport::getFeature(std::uint8_t* buffer, std::size_t capacity) {
  if (device_ == nullptr) return -1;
  return hid_get_feature_report(device_, buffer, capacity);
}

std::string HidapiTransport::lastError() const {
  return device_ != nullptr ? narrow(hid_error(device_)) : "device not open";
}

}  // namespace hes::hid
