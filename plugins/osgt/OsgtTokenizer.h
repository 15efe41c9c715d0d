#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "sg/io/Diagnostic.h"
#include "sg/io/TextScanner.h"

namespace hes::osgt {

// One lexical unit of an .osgt file. OpenSceneGraph's ASCII streams separate everything by white
// space except double-quoted strings, so a token is a word, a string, or a lone brace.
struct OsgtToken {
  enum class Kind { Word, String, Open, Close, End };
  Kind kind = Kind::End;
  std::string_view word;  // Word: the text itself (a view into the file)
  std::string string;     // String: the text with its escapes resolved
  std::uint32_t line = 0;
  std::uint32_t column = 0;

  bool isWord(std::string_view text) const { return kind == Kind::Word && word == text; }
  // How the token reads in an error message.
  std::string describe() const;
};

// Splits OSGT text into tokens with one token of look-ahead, on top of sg::TextScanner so that
// every token knows its line and column.
class OsgtTokenizer {
 public:
  OsgtTokenizer(std::string_view text, std::string fileName);

  const OsgtToken& peek();
  OsgtToken next();
  // Bytes not yet consumed (the peeked token counts as consumed): an upper bound on how much any
  // declared element count can still hold.
  std::size_t remainingBytes() const { return text_.size() - scanner_.offset(); }
  const std::string& fileName() const { return scanner_.fileName(); }

  sg::Diagnostic errorAt(const OsgtToken& token, std::string message) const;

 private:
  OsgtToken lex();

  std::string_view text_;
  sg::TextScanner scanner_;
  std::optional<OsgtToken> peeked_;
};

}  // namespace hes::osgt
