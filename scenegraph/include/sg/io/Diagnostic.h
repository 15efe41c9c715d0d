#pragma once

#include <cstdint>
#include <string>

namespace sg {

// Where and why something in a user's file went wrong. Text formats give line and column
// (1-based); binary formats give a byte offset.
struct Diagnostic {
  std::string file;
  std::string message;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::int64_t byteOffset = -1;

  static Diagnostic at(std::string file, std::uint32_t line, std::uint32_t column,
                       std::string message) {
    return Diagnostic{std::move(file), std::move(message), line, column, -1};
  }
  static Diagnostic atByte(std::string file, std::int64_t offset, std::string message) {
    return Diagnostic{std::move(file), std::move(message), 0, 0, offset};
  }
  static Diagnostic inFile(std::string file, std::string message) {
    return Diagnostic{std::move(file), std::move(message), 0, 0, -1};
  }

  // "file:line:column: message", "file: byte N: message" or "file: message".
  std::string format() const;
};

}  // namespace sg
