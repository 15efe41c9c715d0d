#include "PlyScalarType.h"

#include <array>
#include <utility>

namespace hes::ply {

std::optional<PlyScalarType> parseScalarType(std::string_view name) {
  using T = PlyScalarType;
  static constexpr std::array<std::pair<std::string_view, T>, 16> names{{
      {"char", T::Int8},
      {"int8", T::Int8},
      {"uchar", T::UInt8},
      {"uint8", T::UInt8},
      {"short", T::Int16},
      {"int16", T::Int16},
      {"ushort", T::UInt16},
      {"uint16", T::UInt16},
      {"int", T::Int32},
      {"int32", T::Int32},
      {"uint", T::UInt32},
      {"uint32", T::UInt32},
      {"float", T::Float32},
      {"float32", T::Float32},
      {"double", T::Float64},
      {"float64", T::Float64},
  }};
  for (const auto& [spelling, type] : names)
    if (spelling == name) return type;
  return std::nullopt;
}

std::size_t sizeOf(PlyScalarType type) {
  switch (type) {
    case PlyScalarType::Int8:
    case PlyScalarType::UInt8:
      return 1;
    case PlyScalarType::Int16:
    case PlyScalarType::UInt16:
      return 2;
    case PlyScalarType::Int32:
    case PlyScalarType::UInt32:
    case PlyScalarType::Float32:
      return 4;
    case PlyScalarType::Float64:
      return 8;
  }
  return 1;
}

bool isInteger(PlyScalarType type) {
  return type != PlyScalarType::Float32 && type != PlyScalarType::Float64;
}

const char* nameOf(PlyScalarType type) {
  switch (type) {
    case PlyScalarType::Int8:
      return "char";
    case PlyScalarType::UInt8:
      return "uchar";
    case PlyScalarType::Int16:
      return "short";
    case PlyScalarType::UInt16:
      return "ushort";
    case PlyScalarType::Int32:
      return "int";
    case PlyScalarType::UInt32:
      return "uint";
    case PlyScalarType::Float32:
      return "float";
    case PlyScalarType::Float64:
      return "double";
  }
  return "?";
}

std::int64_t minimumOf(PlyScalarType type) {
  switch (type) {
    case PlyScalarType::Int8:
      return -128;
    case PlyScalarType::Int16:
      return -32768;
    case PlyScalarType::Int32:
      return -2147483648LL;
    default:
      return 0;
  }
}

std::int64_t maximumOf(PlyScalarType type) {
  switch (type) {
    case PlyScalarType::Int8:
      return 127;
    case PlyScalarType::UInt8:
      return 255;
    case PlyScalarType::Int16:
      return 32767;
    case PlyScalarType::UInt16:
      return 65535;
    case PlyScalarType::Int32:
      return 2147483647LL;
    case PlyScalarType::UInt32:
      return 4294967295LL;
    default:
      return 0;
  }
}

}  // namespace hes::ply
