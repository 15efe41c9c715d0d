#include "PlyAsciiCursor.h"

#include <charconv>

namespace hes::ply {

namespace {

std::string shown(std::string_view token) {
  std::string out;
  for (std::size_t i = 0; i < token.size() && i < 32; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    out += (c >= 0x20 && c < 0x7f) ? char(c) : '?';
  }
  if (token.size() > 32) out += "...";
  return "'" + out + "'";
}

// from_chars, which also rejects the leading '+' that some writers emit.
template <class T>
bool parse(std::string_view token, T& value) {
  if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);
  auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
}

}  // namespace

PlyAsciiCursor::PlyAsciiCursor(std::string_view body, std::uint32_t firstLine, std::string fileName)
    : scanner_(body, std::move(fileName)), body_(body), lineOffset_(firstLine - 1) {}

std::string_view PlyAsciiCursor::next(PlyScalarType type) {
  const std::string_view token = scanner_.token();
  if (token.empty()) {
    sg::Diagnostic d =
        scanner_.errorHere(std::string("unexpected end of file, reading a ") + nameOf(type));
    d.line += lineOffset_;
    failure_ = std::move(d);
  }
  return token;
}

bool PlyAsciiCursor::readNumber(PlyScalarType type, double& value) {
  const std::string_view token = next(type);
  if (token.empty()) return false;
  if (!parse(token, value)) {
    failure_ = at("expected a number, found " + shown(token));
    return false;
  }
  return true;
}

bool PlyAsciiCursor::readInteger(PlyScalarType type, std::int64_t& value) {
  const std::string_view token = next(type);
  if (token.empty()) return false;
  if (!isInteger(type) || !parse(token, value)) {
    failure_ = at("expected an integer, found " + shown(token));
    return false;
  }
  if (value < minimumOf(type) || value > maximumOf(type)) {
    failure_ = at(std::to_string(value) + " does not fit in a " + nameOf(type));
    return false;
  }
  return true;
}

bool PlyAsciiCursor::skip(PlyScalarType type) {
  double value = 0.0;
  return readNumber(type, value);
}

sg::Diagnostic PlyAsciiCursor::at(std::string message) const {
  sg::Diagnostic d = scanner_.errorAtToken(std::move(message));
  d.line += lineOffset_;
  return d;
}

}  // namespace hes::ply
