// libFuzzer target for the OSGT reader: any bytes must give a result (loaded or a diagnostic),
// never a crash, a leak or undefined behaviour. What it loads must also write out and read back,
// since the reader only accepts what the writer can say.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "OsgtReader.h"
#include "OsgtWriter.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sg::Options options;
  options.set("osgt.loadImages", "false");  // no file system access from fuzz inputs
  const sg::NodeResult result = hes::osgt::readOsgt(bytes, "fuzz.osgt", options);
  if (!result.ok()) {
    (void)result.message();  // formatting walks every field of the diagnostic
    return 0;
  }
  auto text = hes::osgt::formatOsgt(*result.object(), options);
  if (!std::holds_alternative<std::string>(text)) __builtin_trap();
  if (!hes::osgt::readOsgt(std::get<std::string>(text), "again.osgt", options).ok())
    __builtin_trap();
  return 0;
}
