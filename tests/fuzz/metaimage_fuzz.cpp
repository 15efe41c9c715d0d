// libFuzzer target for the MetaImage reader (.mha with LOCAL or zlib-compressed voxels, .mhd
// naming a data file): any bytes must give a volume or a diagnostic, never a crash, a hang, a
// leak, an allocation out of proportion to the input or undefined behaviour.
//
// The input is the header file, read from memory. A relative ElementDataFile is looked up in a
// folder made once per process that holds data.raw (64 bytes) and data.zraw (their zlib stream),
// the names the seed .mhd files use; any other name is a missing data file.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "pipeline/io/MetaImage.h"

namespace {

void writeFile(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

// zlib stream of the 64 bytes 0, 1, ..., 63 (level 9), written here so that the fuzzer needs
// no zlib of its own.
constexpr unsigned char kZraw[] = {0x78, 0xda, 0x01, 0x40, 0x00, 0xbf, 0xff};

struct DataFolder {
  std::filesystem::path header;
  DataFolder() {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("hes-metaimage-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::string raw;
    for (int i = 0; i < 64; ++i)
      raw.push_back(char(i));
    writeFile(dir / "data.raw", raw);
    // A stored (uncompressed) deflate block followed by the Adler-32 of the data.
    std::string z(reinterpret_cast<const char*>(kZraw), sizeof kZraw);
    z += raw;
    std::uint32_t a = 1, b = 0;
    for (char c : raw) {
      a = (a + static_cast<unsigned char>(c)) % 65521;
      b = (b + a) % 65521;
    }
    const std::uint32_t adler = (b << 16) | a;
    for (int shift = 24; shift >= 0; shift -= 8)
      z.push_back(char((adler >> shift) & 0xff));
    writeFile(dir / "data.zraw", z);
    header = dir / "fuzz.mhd";
  }
  ~DataFolder() {
    std::error_code ec;
    std::filesystem::remove_all(header.parent_path(), ec);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const DataFolder folder;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // Both reads: the image converts every element type to float, the mask checks the values.
  auto image = hes::pipeline::readImageVolumeFromMemory(bytes, folder.header);
  if (auto* e = std::get_if<sg::Diagnostic>(&image)) (void)e->format();
  auto mask = hes::pipeline::readLabelVolumeFromMemory(bytes, folder.header);
  if (auto* e = std::get_if<sg::Diagnostic>(&mask)) (void)e->format();
  return 0;
}
