#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace hes::ply {

// The eight scalar types of the PLY format (Turk, 1994), however the header spells them.
enum class PlyScalarType : std::uint8_t {
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

// Accepts both the original names (char, uchar, ..., double) and the sized aliases
// (int8, uint8, ..., float64).
std::optional<PlyScalarType> parseScalarType(std::string_view name);

std::size_t sizeOf(PlyScalarType type);
bool isInteger(PlyScalarType type);
const char* nameOf(PlyScalarType type);

// The range of an integer type; used to range-check ASCII values and to map integer colours to
// [0, 1] (uchar 255 -> 1.0).
std::int64_t minimumOf(PlyScalarType type);
std::int64_t maximumOf(PlyScalarType type);

}  // namespace hes::ply
