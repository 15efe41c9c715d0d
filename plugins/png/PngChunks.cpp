#include "PngChunks.h"

#include <cctype>

namespace hes::png {

namespace {

constexpr std::uint64_t kSignatureBytes = 8;

std::uint32_t bigEndian32(std::string_view bytes, std::uint64_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v = (v << 8) | static_cast<unsigned char>(bytes[at + std::uint64_t(i)]);
  return v;
}

}  // namespace

std::optional<PngChunk> chunkAt(std::string_view bytes, std::uint64_t offset) {
  std::uint64_t at = kSignatureBytes;
  if (offset < at) return std::nullopt;
  while (at < bytes.size()) {
    PngChunk chunk;
    chunk.start = at;
    if (bytes.size() - at >= 8) {
      for (std::uint64_t i = 4; i < 8; ++i) {
        const unsigned char c = static_cast<unsigned char>(bytes[at + i]);
        if (!std::isalpha(c)) {
          chunk.type.clear();
          break;
        }
        chunk.type += char(c);
      }
      chunk.end = at + 12 + bigEndian32(bytes, at);
    } else {
      chunk.end = at + 12;  // the file ends inside the chunk's length and type
    }
    if (offset < chunk.end) return chunk;
    at = chunk.end;
  }
  return std::nullopt;
}

std::string describeChunkAt(std::string_view bytes, std::uint64_t offset) {
  const std::optional<PngChunk> chunk = chunkAt(bytes, offset);
  if (!chunk) return {};
  return " (" + (chunk->type.empty() ? std::string("a damaged chunk") : "chunk " + chunk->type) +
         " at byte " + std::to_string(chunk->start) + ")";
}

}  // namespace hes::png
