#include "StlBinaryReader.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "StlMeshBuilder.h"
#include "sg/nodes/Group.h"

namespace hes::stl {

namespace {

std::uint32_t readU32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return std::uint32_t(u[0]) | std::uint32_t(u[1]) << 8 | std::uint32_t(u[2]) << 16 |
         std::uint32_t(u[3]) << 24;
}

glm::vec3 readVec3(const char* p) {
  return glm::vec3(std::bit_cast<float>(readU32(p)), std::bit_cast<float>(readU32(p + 4)),
                   std::bit_cast<float>(readU32(p + 8)));
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

std::uint32_t binaryFacetCount(std::string_view bytes) {
  return readU32(bytes.data() + 80);
}

sg::NodeResult readStlBinary(std::string_view bytes, const std::string& fileName, bool weld) {
  if (bytes.size() < kBinaryHeaderBytes)
    return sg::NodeResult::failure(sg::Diagnostic::atByte(
        fileName, std::int64_t(bytes.size()),
        "not an STL file: too short for a binary STL header (" + std::to_string(bytes.size()) +
            " bytes, the header alone is 84) and it does not start with 'solid'"));
  const std::uint64_t count = binaryFacetCount(bytes);
  const std::uint64_t available = (bytes.size() - kBinaryHeaderBytes) / kBinaryFacetBytes;
  if (count > available) {
    const std::uint64_t needed = kBinaryHeaderBytes + count * kBinaryFacetBytes;
    // A count many times what the file could hold is a wrong header or not STL at all, reported
    // at the count; otherwise the file was cut short, reported where its first incomplete facet
    // starts. (Only the wording and the offset depend on this guess.)
    const bool cutShort = available > 0 && count <= 16 * available;
    const std::int64_t where =
        cutShort ? std::int64_t(kBinaryHeaderBytes + available * kBinaryFacetBytes) : 80;
    return sg::NodeResult::failure(sg::Diagnostic::atByte(
        fileName, where,
        "binary STL header claims " + std::to_string(count) + " facets (" + std::to_string(needed) +
            " bytes) but the file has only " + std::to_string(bytes.size()) + " bytes" +
            (cutShort ? ": the file is truncated after facet " + std::to_string(available)
                      : ": the file is truncated or not an STL file")));
  }
  if (count * 3 > std::numeric_limits<std::uint32_t>::max())
    return sg::NodeResult::failure(sg::Diagnostic::atByte(
        fileName, 80, "binary STL with " + std::to_string(count) + " facets is too large"));

  std::vector<sg::Diagnostic> warnings;
  const std::uint64_t end = kBinaryHeaderBytes + count * kBinaryFacetBytes;
  if (end < bytes.size())
    warnings.push_back(sg::Diagnostic::atByte(fileName, std::int64_t(end),
                                              std::to_string(bytes.size() - end) +
                                                  " bytes after the " + std::to_string(count) +
                                                  " facets the header announces were ignored"));

  StlMeshBuilder builder(weld);
  builder.beginSolid({});
  for (std::uint64_t i = 0; i < count; ++i) {
    const char* record = bytes.data() + kBinaryHeaderBytes + i * kBinaryFacetBytes;
    const glm::vec3 normal = readVec3(record);
    const glm::vec3 a = readVec3(record + 12);
    const glm::vec3 b = readVec3(record + 24);
    const glm::vec3 c = readVec3(record + 36);
    if (!finite(a) || !finite(b) || !finite(c))
      return sg::NodeResult::failure(
          sg::Diagnostic::atByte(fileName, std::int64_t(record - bytes.data() + 12),
                                 "facet " + std::to_string(i + 1) + " of " + std::to_string(count) +
                                     " has a corner coordinate that is not a finite number"),
          std::move(warnings));
    builder.addFacet(normal, a, b, c);
  }
  return sg::NodeResult::loaded(builder.finish(), std::move(warnings));
}

}  // namespace hes::stl
