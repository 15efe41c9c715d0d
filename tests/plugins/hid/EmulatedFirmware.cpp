#include "EmulatedFirmware.h"

#include "HidDeviceTable.h"

namespace hid_test {

HidDeviceInfo armInfo(const std::string& serial) {
  HidDeviceInfo info;
  info.vendorId = hes::hid::kRawArmVendorId;
  info.productId = hes::hid::kRawArmProductId;
  info.serial = serial;
  info.manufacturer = "HES test";
  info.product = "emulated arm";
  info.usagePage = 0xFFAB;  // vendor-defined, as raw-HID firmware declares
  info.usage = 0x0200;
  return info;
}

HidDeviceInfo pidInfo(const std::string& serial) {
  HidDeviceInfo info;
  info.vendorId = 0x1209;
  info.productId = 0x0002;  // not in the table: found by its usage page
  info.serial = serial;
  info.manufacturer = "HES test";
  info.product = "emulated FFB joystick";
  info.usagePage = hes::hid::kPidUsagePage;
  info.usage = 0x0001;
  return info;
}

void EmulatedArm::sendReport() {
  hes::hid::RawArmInput input;
  input.sequence = sequence_++;
  input.counts = counts_;
  input.buttons = buttons_;
  input.status = status_;
  std::array<std::uint8_t, hes::hid::kRawArmInputSize> bytes;
  hes::hid::encodeRawArmInput(input, bytes);
  pushInput(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
}

void EmulatedArm::onOutputReport(const std::uint8_t* report, std::size_t length) {
  hes::hid::RawArmOutput output;
  if (hes::hid::parseRawArmOutput(report, length, output)) {
    outputs_.push_back(output);
  } else {
    ++malformedOutputs_;
  }
}

void EmulatedPidJoystick::sendStick(std::int16_t x, std::int16_t y, std::uint16_t buttons) {
  std::vector<std::uint8_t> r(hes::hid::kPidInputSize, 0);
  r[0] = layout_.inputId;
  r[1] = static_cast<std::uint8_t>(x & 0xff);
  r[2] = static_cast<std::uint8_t>((x >> 8) & 0xff);
  r[3] = static_cast<std::uint8_t>(y & 0xff);
  r[4] = static_cast<std::uint8_t>((y >> 8) & 0xff);
  r[5] = static_cast<std::uint8_t>(buttons & 0xff);
  r[6] = static_cast<std::uint8_t>(buttons >> 8);
  pushInput(std::move(r));
}

bool EmulatedPidJoystick::onSetFeature(const std::uint8_t* report, std::size_t length) {
  if (length >= 2 && report[0] == layout_.createNewEffectId &&
      report[1] == layout_.constantForceType) {
    pendingBlock_ = blockLoadStatus_ == 1 ? nextBlock_++ : 0;
    return true;
  }
  return false;
}

int EmulatedPidJoystick::onGetFeature(std::uint8_t* buffer, std::size_t capacity) {
  if (buffer[0] != layout_.blockLoadId || capacity < hes::hid::kPidBlockLoadSize) return -1;
  buffer[1] = pendingBlock_;
  buffer[2] = blockLoadStatus_;
  buffer[3] = 0x00;
  buffer[4] = 0x10;
  return static_cast<int>(hes::hid::kPidBlockLoadSize);
}

void EmulatedPidJoystick::onOutputReport(const std::uint8_t* report, std::size_t length) {
  if (length < 2) return;
  const std::uint8_t block = report[1];
  if (report[0] == layout_.deviceControlId) {
    if (report[1] == 1) actuatorsEnabled_ = true;
    if (report[1] == 2) actuatorsEnabled_ = false;
    if (report[1] == 4) {
      ++resets_;
      running_.fill(false);
    }
  } else if (report[0] == layout_.setConstantForceId && length >= 4 && block < 8) {
    magnitude_[block] = static_cast<std::int16_t>(report[2] | (report[3] << 8));
  } else if (report[0] == layout_.effectOperationId && length >= 3 && block < 8) {
    if (report[2] == 1 || report[2] == 2) running_[block] = true;
    if (report[2] == 3) running_[block] = false;
  }
}

}  // namespace hid_test
