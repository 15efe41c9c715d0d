// libFuzzer target for the PNG reader: any bytes must give an image or a diagnostic, never a
// crash, a leak or undefined behaviour (libpng's errors arrive by longjmp; nothing of ours may be
// skipped by it). What it reads must also write out and read back to the same pixels.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "PngReader.h"
#include "PngWriter.h"
#include "sg/state/Image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sg::Options options;
  options.set("image.maxBytes", "16777216");  // a 64 KiB input need not take 256 MiB
  const sg::ImageResult result = hes::png::readPng(bytes, "fuzz.png", options);
  if (!result.ok()) {
    (void)result.message();  // formatting walks every field of the diagnostic
    return 0;
  }
  const sg::Image& image = *result.object();
  sg::Options fast;
  fast.set("png.compressionLevel", "1");
  auto encoded = hes::png::encodePng(image, "again.png", fast);
  if (!std::holds_alternative<std::string>(encoded)) __builtin_trap();
  const sg::ImageResult again =
      hes::png::readPng(std::get<std::string>(encoded), "again.png", options);
  if (!again.ok()) __builtin_trap();
  const sg::Image& back = *again.object();
  if (back.width != image.width || back.height != image.height || back.channels != image.channels ||
      back.pixelType != image.pixelType || back.data != image.data)
    __builtin_trap();
  return 0;
}
