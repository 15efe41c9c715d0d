// libFuzzer target for hes-view's two text inputs: --script files and kiosk configs. Any bytes
// must give a script, a config or a diagnostic, never a crash or undefined behaviour. The first
// byte picks the parser, so one corpus holds both kinds.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "interact/InputScript.h"
#include "interact/KioskConfig.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1u) {
    auto script = hes::interact::InputScript::parse(text, "fuzz.txt");
    if (auto* parsed = std::get_if<hes::interact::InputScript>(&script))
      (void)parsed->takeDue(1.0e9);
  } else {
    (void)hes::interact::parseKioskConfig(text, "fuzz.json");
  }
  return 0;
}
