// libFuzzer target for the PLY reader: any bytes must give a result (loaded or a diagnostic),
// never a crash, a leak or undefined behaviour.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "PlyReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const sg::Options options;
  const sg::NodeResult result = hes::ply::readPly(bytes, "fuzz.ply", options);
  // Formatting the message walks every field of the diagnostic.
  if (!result.ok()) (void)result.message();
  return 0;
}
