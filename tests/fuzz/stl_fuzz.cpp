// libFuzzer target for the STL reader: any bytes, ASCII or binary, welded or not, must give a
// result or a diagnostic, never a crash, a leak or undefined behaviour.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "StlReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sg::Options plain;
  (void)hes::stl::readStl(bytes, "fuzz.stl", plain);
  // Welding takes another path through the mesh builder; exercise it on a cheap signal.
  if (size > 0 && (data[size - 1] & 1u)) {
    sg::Options weld;
    weld.set("stl.weld", "1");
    (void)hes::stl::readStl(bytes, "fuzz.stl", weld);
  }
  return 0;
}
