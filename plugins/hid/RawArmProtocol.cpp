#include "RawArmProtocol.h"

#include "LittleEndian.h"

namespace hes::hid {

bool parseRawArmInput(const std::uint8_t* report, std::size_t length, RawArmInput& input) {
  if (report == nullptr || length < kRawArmInputSize || report[0] != kRawArmInputReportId) {
    return false;
  }
  input.sequence = report[1];
  for (int i = 0; i < 3; ++i)
    input.counts[i] = readI32(report + 2 + 4 * i);
  input.buttons = report[14];
  input.status = report[15];
  return true;
}

void encodeRawArmInput(const RawArmInput& input, std::array<std::uint8_t, kRawArmInputSize>& out) {
  out.fill(0);
  out[0] = kRawArmInputReportId;
  out[1] = input.sequence;
  for (int i = 0; i < 3; ++i)
    writeI32(out.data() + 2 + 4 * i, input.counts[i]);
  out[14] = input.buttons;
  out[15] = input.status;
}

void encodeRawArmOutput(const RawArmOutput& output,
                        std::array<std::uint8_t, kRawArmOutputSize>& out) {
  out.fill(0);
  out[0] = kRawArmOutputReportId;
  for (int i = 0; i < 3; ++i)
    writeI16(out.data() + 1 + 2 * i, output.currentsMa[i]);
  out[7] = static_cast<std::uint8_t>((output.enable ? 1u : 0u) | ((output.keepAlive & 0x7fu) << 1));
  out[8] = output.watchdogMs;
}

bool parseRawArmOutput(const std::uint8_t* report, std::size_t length, RawArmOutput& output) {
  if (report == nullptr || length < kRawArmOutputSize || report[0] != kRawArmOutputReportId) {
    return false;
  }
  for (int i = 0; i < 3; ++i)
    output.currentsMa[i] = readI16(report + 1 + 2 * i);
  output.enable = (report[7] & 1u) != 0;
  output.keepAlive = static_cast<std::uint8_t>(report[7] >> 1);
  output.watchdogMs = report[8];
  return true;
}

}  // namespace hes::hid
