#include "OsgtTokenizer.h"

#include "OsgtReadContext.h"

namespace hes::osgt {

std::string OsgtToken::describe() const {
  switch (kind) {
    case Kind::Word: {
      constexpr std::size_t kMax = 40;
      std::string shown(word.substr(0, kMax));
      if (word.size() > kMax) shown += "...";
      return "'" + shown + "'";
    }
    case Kind::String:
      return "a quoted string";
    case Kind::Open:
      return "'{'";
    case Kind::Close:
      return "'}'";
    case Kind::End:
      return "the end of the file";
  }
  return "a token";
}

OsgtTokenizer::OsgtTokenizer(std::string_view text, std::string fileName)
    : text_(text), scanner_(text, std::move(fileName)) {}

const OsgtToken& OsgtTokenizer::peek() {
  if (!peeked_) peeked_ = lex();
  return *peeked_;
}

OsgtToken OsgtTokenizer::next() {
  if (peeked_) {
    OsgtToken token = std::move(*peeked_);
    peeked_.reset();
    return token;
  }
  return lex();
}

OsgtToken OsgtTokenizer::lex() {
  OsgtToken token;
  scanner_.skipWhitespace();
  token.line = scanner_.lineNumber();
  token.column = scanner_.column();
  if (scanner_.offset() >= text_.size()) {
    token.kind = OsgtToken::Kind::End;
    return token;
  }
  if (text_[scanner_.offset()] == '"') {
    std::optional<std::string> text = scanner_.quoted();
    if (!text) throw OsgtError(errorAt(token, "unterminated quoted string"));
    token.kind = OsgtToken::Kind::String;
    token.string = std::move(*text);
    return token;
  }
  token.word = scanner_.token();
  if (token.word == "{")
    token.kind = OsgtToken::Kind::Open;
  else if (token.word == "}")
    token.kind = OsgtToken::Kind::Close;
  else
    token.kind = OsgtToken::Kind::Word;
  return token;
}

sg::Diagnostic OsgtTokenizer::errorAt(const OsgtToken& token, std::string message) const {
  return sg::Diagnostic::at(scanner_.fileName(), token.line, token.column, std::move(message));
}

}  // namespace hes::osgt
