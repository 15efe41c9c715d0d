#include "sg/io/TextScanner.h"

#include <cctype>
#include <charconv>
#include <cstdlib>

namespace sg {

namespace {
bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
}  // namespace

void TextScanner::advance() {
  if (text_[pos_] == '\n') {
    ++line_;
    column_ = 1;
  } else {
    ++column_;
  }
  ++pos_;
}

void TextScanner::skipWhitespace() {
  while (pos_ < text_.size() && isSpace(text_[pos_]))
    advance();
}

bool TextScanner::atEnd() {
  skipWhitespace();
  return pos_ >= text_.size();
}

std::string_view TextScanner::token() {
  skipWhitespace();
  tokenLine_ = line_;
  tokenColumn_ = column_;
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !isSpace(text_[pos_]))
    advance();
  return text_.substr(start, pos_ - start);
}

std::string_view TextScanner::peekToken() {
  skipWhitespace();
  std::size_t end = pos_;
  while (end < text_.size() && !isSpace(text_[end]))
    ++end;
  return text_.substr(pos_, end - pos_);
}

std::string_view TextScanner::line() {
  tokenLine_ = line_;
  tokenColumn_ = column_;
  const std::size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n')
    advance();
  std::string_view result = text_.substr(start, pos_ - start);
  if (!result.empty() && result.back() == '\r') result.remove_suffix(1);
  if (pos_ < text_.size()) advance();
  return result;
}

std::optional<std::string> TextScanner::quoted() {
  skipWhitespace();
  tokenLine_ = line_;
  tokenColumn_ = column_;
  if (pos_ >= text_.size() || text_[pos_] != '"') return std::nullopt;
  advance();
  std::string out;
  while (pos_ < text_.size() && text_[pos_] != '"') {
    char c = text_[pos_];
    if (c == '\\' && pos_ + 1 < text_.size()) {
      advance();
      c = text_[pos_];
      switch (c) {
        case 'n':
          c = '\n';
          break;
        case 't':
          c = '\t';
          break;
        case 'r':
          c = '\r';
          break;
        default:
          break;
      }
    }
    out.push_back(c);
    advance();
  }
  if (pos_ >= text_.size()) return std::nullopt;  // unterminated
  advance();
  return out;
}

std::optional<double> TextScanner::number() {
  const std::string_view t = token();
  if (t.empty()) return std::nullopt;
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec == std::errc() && ptr == t.data() + t.size()) return value;
  // from_chars rejects a leading '+', which some writers emit.
  if (t.size() > 1 && t[0] == '+') {
    auto [p2, e2] = std::from_chars(t.data() + 1, t.data() + t.size(), value);
    if (e2 == std::errc() && p2 == t.data() + t.size()) return value;
  }
  return std::nullopt;
}

std::optional<std::int64_t> TextScanner::integer() {
  const std::string_view t = token();
  std::int64_t value = 0;
  auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) return std::nullopt;
  return value;
}

std::optional<std::uint64_t> TextScanner::unsignedInteger() {
  const std::string_view t = token();
  std::uint64_t value = 0;
  auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) return std::nullopt;
  return value;
}

Diagnostic TextScanner::errorHere(std::string message) const {
  return Diagnostic::at(file_, line_, column_, std::move(message));
}

Diagnostic TextScanner::errorAtToken(std::string message) const {
  return Diagnostic::at(file_, tokenLine_, tokenColumn_, std::move(message));
}

}  // namespace sg
