// libFuzzer target for the hid plugin's input-report parsers: any bytes, cut into reports by a
// length prefix, go through the raw-arm and PID parsers directly and through both drivers' read
// paths over an emulated transport; never a crash, a hang or undefined behaviour.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "EmulatedTransport.h"
#include "PidDriver.h"
#include "PidProtocol.h"
#include "RawArmDriver.h"
#include "RawArmProtocol.h"

namespace {

class Replay : public hes::hid::EmulatedHidDevice {
 public:
  Replay() : EmulatedHidDevice(hes::hid::HidDeviceInfo{}) {}
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::vector<std::uint8_t>> reports;
  for (std::size_t at = 0; at < size;) {
    const std::size_t length = data[at++] % 65;
    const std::size_t take = length < size - at ? length : size - at;
    reports.emplace_back(data + at, data + at + take);
    at += take;
  }
  hes::hid::PidLayout odd;  // a layout with fields past the common report's end
  odd.inputXOffset = 9;
  odd.inputButtonsOffset = 30;
  for (const auto& report : reports) {
    hes::hid::RawArmInput arm;
    (void)hes::hid::parseRawArmInput(report.data(), report.size(), arm);
    hes::hid::RawArmOutput out;
    (void)hes::hid::parseRawArmOutput(report.data(), report.size(), out);
    hes::hid::PidJoystickInput stick;
    (void)hes::hid::parsePidJoystickInput(hes::hid::kCommonPidLayout, report.data(), report.size(),
                                          stick);
    (void)hes::hid::parsePidJoystickInput(odd, report.data(), report.size(), stick);
    hes::hid::PidBlockLoad load;
    (void)hes::hid::parsePidBlockLoad(hes::hid::kCommonPidLayout, report.data(), report.size(),
                                      load);
  }
  for (int protocol = 0; protocol < 2; ++protocol) {
    auto device = std::make_shared<Replay>();
    hes::hid::EmulatedTransport transport;
    transport.add(device);
    std::string error;
    if (!transport.open(0, 0, "", error)) return 0;
    for (const auto& report : reports)
      device->pushInput(report);
    hes::hid::RawArmDriver arm;
    hes::hid::PidDriver pid(hes::hid::kCommonPidLayout);
    sg::haptics::DeviceState state;
    for (int tick = 0; tick < 4; ++tick) {
      if (protocol == 0) {
        (void)arm.read(transport, state);
        (void)arm.write(transport, {1.0, -2.0, 0.5});
      } else {
        (void)pid.read(transport, state);
        (void)pid.write(transport, {1.0, -2.0, 0.5});
      }
    }
  }
  return 0;
}
