#include "PlyBinaryCursor.h"

#include <bit>
#include <cstring>

namespace hes::ply {

namespace {

template <class T>
T load(const unsigned char* p, bool swap) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

}  // namespace

PlyBinaryCursor::PlyBinaryCursor(std::string_view body, std::uint64_t bodyOffset, bool bigEndian,
                                 std::string fileName)
    : body_(body),
      bodyOffset_(bodyOffset),
      swap_(bigEndian != (std::endian::native == std::endian::big)),
      file_(std::move(fileName)) {}

const unsigned char* PlyBinaryCursor::take(PlyScalarType type) {
  valueStart_ = pos_;
  const std::size_t size = sizeOf(type);
  if (body_.size() - pos_ < size) {
    failure_ = at(std::string("unexpected end of data, reading a ") + nameOf(type));
    return nullptr;
  }
  const auto* p = reinterpret_cast<const unsigned char*>(body_.data()) + pos_;
  pos_ += size;
  return p;
}

bool PlyBinaryCursor::readNumber(PlyScalarType type, double& value) {
  const unsigned char* p = take(type);
  if (!p) return false;
  switch (type) {
    case PlyScalarType::Int8:
      value = load<std::int8_t>(p, false);
      break;
    case PlyScalarType::UInt8:
      value = load<std::uint8_t>(p, false);
      break;
    case PlyScalarType::Int16:
      value = load<std::int16_t>(p, swap_);
      break;
    case PlyScalarType::UInt16:
      value = load<std::uint16_t>(p, swap_);
      break;
    case PlyScalarType::Int32:
      value = load<std::int32_t>(p, swap_);
      break;
    case PlyScalarType::UInt32:
      value = load<std::uint32_t>(p, swap_);
      break;
    case PlyScalarType::Float32:
      value = load<float>(p, swap_);
      break;
    case PlyScalarType::Float64:
      value = load<double>(p, swap_);
      break;
  }
  return true;
}

bool PlyBinaryCursor::readInteger(PlyScalarType type, std::int64_t& value) {
  if (!isInteger(type)) {
    valueStart_ = pos_;
    failure_ = at(std::string("expected an integer type, not ") + nameOf(type));
    return false;
  }
  const unsigned char* p = take(type);
  if (!p) return false;
  switch (type) {
    case PlyScalarType::Int8:
      value = load<std::int8_t>(p, false);
      break;
    case PlyScalarType::UInt8:
      value = load<std::uint8_t>(p, false);
      break;
    case PlyScalarType::Int16:
      value = load<std::int16_t>(p, swap_);
      break;
    case PlyScalarType::UInt16:
      value = load<std::uint16_t>(p, swap_);
      break;
    case PlyScalarType::Int32:
      value = load<std::int32_t>(p, swap_);
      break;
    case PlyScalarType::UInt32:
      value = load<std::uint32_t>(p, swap_);
      break;
    default:
      break;
  }
  return true;
}

bool PlyBinaryCursor::skip(PlyScalarType type) {
  return take(type) != nullptr;
}

sg::Diagnostic PlyBinaryCursor::at(std::string message) const {
  return sg::Diagnostic::atByte(file_, std::int64_t(bodyOffset_ + valueStart_), std::move(message));
}

}  // namespace hes::ply
