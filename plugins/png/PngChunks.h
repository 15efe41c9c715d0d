#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hes::png {

// A chunk as the file lays it out: 4 bytes length, 4 bytes type, data, 4 bytes CRC.
struct PngChunk {
  std::string type;         // the four letters, or empty when they are not letters
  std::uint64_t start = 0;  // offset of its length field
  std::uint64_t end = 0;    // one past its CRC as its length says (may lie past the file's end)
};

// The chunk that covers byte `offset` of a PNG file, walking the chunk lengths from the
// signature on; nothing when the offset is in the signature or the walk cannot get there.
std::optional<PngChunk> chunkAt(std::string_view bytes, std::uint64_t offset);

// " (chunk IDAT at byte 41)", or "" when no chunk is known there: appended to a message.
std::string describeChunkAt(std::string_view bytes, std::uint64_t offset);

}  // namespace hes::png
