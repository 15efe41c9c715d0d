#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "sg/io/Diagnostic.h"

namespace sg {

// A cursor over text held in memory that knows its line and column, for the text parsers of the
// plugins (ASCII PLY and STL, OSGT) so that every error can say where it happened.
class TextScanner {
 public:
  TextScanner(std::string_view text, std::string fileName)
      : text_(text), file_(std::move(fileName)) {}

  bool atEnd();  // after skipping white space
  void skipWhitespace();
  // The next run of non-space characters; empty at the end.
  std::string_view token();
  std::string_view peekToken();
  // The rest of the current line (without the newline), and moves to the next line.
  std::string_view line();
  // A double-quoted string with backslash escapes, as OSGT writes them.
  std::optional<std::string> quoted();
  std::optional<double> number();
  std::optional<std::int64_t> integer();
  std::optional<std::uint64_t> unsignedInteger();

  std::uint32_t lineNumber() const { return line_; }
  std::uint32_t column() const { return column_; }
  std::size_t offset() const { return pos_; }
  const std::string& fileName() const { return file_; }

  // A diagnostic at the current position, or at the start of the last token.
  Diagnostic errorHere(std::string message) const;
  Diagnostic errorAtToken(std::string message) const;

 private:
  void advance();
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  std::uint32_t line_ = 1;
  std::uint32_t column_ = 1;
  std::uint32_t tokenLine_ = 1;
  std::uint32_t tokenColumn_ = 1;
};

}  // namespace sg
