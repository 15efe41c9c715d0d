#pragma once

#include <cstdint>
#include <string>

#include "PlyScalarType.h"
#include "sg/io/Diagnostic.h"

namespace hes::ply {

// Reads the values of a PLY body one at a time, whatever its encoding, so that the element
// readers are written once for ASCII and both binary byte orders. A read that fails returns
// false and leaves the reason in failure(), already placed (line for ASCII, byte for binary).
class PlyBodyCursor {
 public:
  virtual ~PlyBodyCursor() = default;

  virtual bool readNumber(PlyScalarType type, double& value) = 0;
  // For list counts and vertex indices: exact, and range-checked against the type.
  virtual bool readInteger(PlyScalarType type, std::int64_t& value) = 0;
  virtual bool skip(PlyScalarType type) = 0;

  // The fewest bytes a value of `type` takes, and the bytes left, so that every count can be
  // checked against the data before anything is allocated or looped over.
  virtual std::uint64_t minimumBytes(PlyScalarType type) const = 0;
  virtual std::uint64_t remainingBytes() const = 0;
  // An upper bound on how many more values of `type` the body can hold.
  std::uint64_t capacityFor(PlyScalarType type) const {
    return remainingBytes() / minimumBytes(type);
  }
  // Bytes after the last value read (binary) or whether anything but blanks is left (ASCII).
  virtual bool hasTrailingData() = 0;

  // A diagnostic at the value read last.
  virtual sg::Diagnostic at(std::string message) const = 0;
  const sg::Diagnostic& failure() const { return failure_; }

 protected:
  sg::Diagnostic failure_;
};

}  // namespace hes::ply
