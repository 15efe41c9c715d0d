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

// The scalar at p, of the file's type, as a Result (integer types are exact in int64_t).
template <class Result>
Result loadAs(PlyScalarType type, const unsigned char* p, bool swap) {
  switch (type) {
    case PlyScalarType::Int8:
      return Result(load<std::int8_t>(p, false));
    case PlyScalarType::UInt8:
      return Result(load<std::uint8_t>(p, false));
    case PlyScalarType::Int16:
      return Result(load<std::int16_t>(p, swap));
    case PlyScalarType::UInt16:
      return Result(load<std::uint16_t>(p, swap));
    case PlyScalarType::Int32:
      return Result(load<std::int32_t>(p, swap));
    case PlyScalarType::UInt32:
      return Result(load<std::uint32_t>(p, swap));
    case PlyScalarType::Float32:
      return Result(load<float>(p, swap));
    case PlyScalarType::Float64:
      return Result(load<double>(p, swap));
  }
  return Result(0);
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
  value = loadAs<double>(type, p, swap_);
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
  value = loadAs<std::int64_t>(type, p, swap_);
  return true;
}

bool PlyBinaryCursor::skip(PlyScalarType type) {
  return take(type) != nullptr;
}

sg::Diagnostic PlyBinaryCursor::at(std::string message) const {
  return sg::Diagnostic::atByte(file_, std::int64_t(bodyOffset_ + valueStart_), std::move(message));
}

}  // namespace hes::ply
