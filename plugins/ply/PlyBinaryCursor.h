#pragma once

#include <string>
#include <string_view>

#include "PlyBodyCursor.h"

namespace hes::ply {

// Values of a binary_little_endian or binary_big_endian body, read with memcpy (the body has no
// alignment) and swapped when the file's byte order is not the machine's.
class PlyBinaryCursor final : public PlyBodyCursor {
 public:
  PlyBinaryCursor(std::string_view body, std::uint64_t bodyOffset, bool bigEndian,
                  std::string fileName);

  bool readNumber(PlyScalarType type, double& value) override;
  bool readInteger(PlyScalarType type, std::int64_t& value) override;
  bool skip(PlyScalarType type) override;
  std::uint64_t minimumBytes(PlyScalarType type) const override { return sizeOf(type); }
  std::uint64_t remainingBytes() const override { return body_.size() - pos_; }
  bool hasTrailingData() override { return pos_ < body_.size(); }
  sg::Diagnostic at(std::string message) const override;

 private:
  // Points at sizeOf(type) readable bytes and advances, or fails at the end of the body.
  const unsigned char* take(PlyScalarType type);

  std::string_view body_;
  std::uint64_t bodyOffset_;
  bool swap_;
  std::string file_;
  std::size_t pos_ = 0;
  std::size_t valueStart_ = 0;
};

}  // namespace hes::ply
