#include "OsgtTextWriter.h"

#include <charconv>
#include <system_error>

namespace hes::osgt {

void OsgtTextWriter::open(std::string_view head) {
  begin().word(head);
  openHere();
}

void OsgtTextWriter::openHere() {
  word("{").end();
  ++indent_;
}

void OsgtTextWriter::close() {
  if (indent_ > 0) --indent_;
  line("}");
}

void OsgtTextWriter::line(std::string_view text) {
  begin().word(text).end();
}

OsgtTextWriter& OsgtTextWriter::begin() {
  if (lineStarted_) end();
  text_.append(std::size_t(indent_) * 2, ' ');
  lineStarted_ = true;
  firstOnLine_ = true;
  return *this;
}

void OsgtTextWriter::separate() {
  if (!firstOnLine_) text_ += ' ';
  firstOnLine_ = false;
}

OsgtTextWriter& OsgtTextWriter::word(std::string_view text) {
  separate();
  text_ += text;
  return *this;
}

OsgtTextWriter& OsgtTextWriter::quoted(std::string_view text) {
  // OpenSceneGraph escapes only the quote and the backslash; any other byte, a newline included,
  // stands for itself inside the quotes.
  separate();
  text_ += '"';
  for (char c : text) {
    if (c == '"' || c == '\\') text_ += '\\';
    text_ += c;
  }
  text_ += '"';
  return *this;
}

OsgtTextWriter& OsgtTextWriter::number(float value) {
  separate();
  char buffer[32];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  text_.append(buffer, ec == std::errc() ? ptr : buffer);
  return *this;
}

OsgtTextWriter& OsgtTextWriter::number(double value) {
  separate();
  char buffer[32];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  text_.append(buffer, ec == std::errc() ? ptr : buffer);
  return *this;
}

OsgtTextWriter& OsgtTextWriter::number(std::int64_t value) {
  separate();
  char buffer[24];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  text_.append(buffer, ec == std::errc() ? ptr : buffer);
  return *this;
}

void OsgtTextWriter::end() {
  if (!lineStarted_) return;
  text_ += '\n';
  lineStarted_ = false;
  constexpr std::size_t kChunk = 1 << 18;
  if (sink_ && text_.size() >= kChunk) flush();
}

void OsgtTextWriter::streamTo(std::ostream* sink) {
  sink_ = sink;
  if (sink_) text_.reserve((1 << 18) + 4096);
}

bool OsgtTextWriter::flush() {
  if (!sink_) return true;
  sink_->write(text_.data(), std::streamsize(text_.size()));
  text_.clear();
  return bool(*sink_);
}

}  // namespace hes::osgt
