#pragma once

#include <string>
#include <string_view>

#include "PlyBodyCursor.h"
#include "sg/io/TextScanner.h"

namespace hes::ply {

// Values of an ASCII body: blank-separated tokens. Records are not required to end at a line
// break (some writers wrap long faces), so only the token order matters.
class PlyAsciiCursor final : public PlyBodyCursor {
 public:
  // `firstLine` is the line number of the body's first byte in the whole file.
  PlyAsciiCursor(std::string_view body, std::uint32_t firstLine, std::string fileName);

  bool readNumber(PlyScalarType type, double& value) override;
  bool readInteger(PlyScalarType type, std::int64_t& value) override;
  bool skip(PlyScalarType type) override;
  // Every value takes at least one character and one separator; the last needs no separator,
  // hence the one byte added to what is left.
  std::uint64_t minimumBytes(PlyScalarType) const override { return 2; }
  std::uint64_t remainingBytes() const override { return body_.size() - scanner_.offset() + 1; }
  bool hasTrailingData() override { return !scanner_.atEnd(); }
  sg::Diagnostic at(std::string message) const override;

 private:
  // The next token, or an empty view (and failure_ set) at the end of the body.
  std::string_view next(PlyScalarType type);

  sg::TextScanner scanner_;
  std::string_view body_;
  std::uint32_t lineOffset_;
};

}  // namespace hes::ply
