#pragma once

#include <string>
#include <string_view>

#include "sg/io/ReadResult.h"

namespace hes::stl {

constexpr std::size_t kBinaryHeaderBytes = 84;  // 80 bytes of text, then a uint32 facet count
constexpr std::size_t kBinaryFacetBytes = 50;   // normal, three corners, a uint16 attribute

// Reads binary STL (little-endian). The attribute word (VisCAM/SolidView colour) is ignored.
sg::NodeResult readStlBinary(std::string_view bytes, const std::string& fileName, bool weld);

// The facet count in the header; only meaningful when bytes.size() >= kBinaryHeaderBytes.
std::uint32_t binaryFacetCount(std::string_view bytes);

}  // namespace hes::stl
