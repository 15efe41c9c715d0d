#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>

namespace hes::osgt {

// Builds OSGT text: one field per line, two spaces of indent per open block, numbers in their
// shortest form that reads back to the same float or double, strings quoted with OpenSceneGraph's
// escapes. The output depends only on what is written, so equal scenes give equal files.
class OsgtTextWriter {
 public:
  // `head {` and one more level of indent.
  void open(std::string_view head);
  // Ends the line being built with ` {` and indents what follows.
  void openHere();
  // `}` one level out.
  void close();
  // A whole line at the current indent.
  void line(std::string_view text);
  // A line built piece by piece.
  OsgtTextWriter& begin();
  OsgtTextWriter& word(std::string_view text);
  OsgtTextWriter& quoted(std::string_view text);
  OsgtTextWriter& number(float value);
  OsgtTextWriter& number(double value);
  OsgtTextWriter& number(std::int64_t value);
  OsgtTextWriter& number(std::uint32_t value) { return number(std::int64_t(value)); }
  OsgtTextWriter& number(int value) { return number(std::int64_t(value)); }
  void end();

  // Hands out the next UniqueID; every object in a file gets one.
  std::uint32_t nextId() { return ++lastId_; }
  std::uint32_t nextArrayId() { return ++lastArrayId_; }

  void reserve(std::size_t bytes) { text_.reserve(bytes); }
  // Sends the text to `sink` in pieces as it is built instead of keeping it all; a scene of
  // millions of numbers then needs no buffer its size.
  void streamTo(std::ostream* sink);
  // Writes what is buffered to the sink; false if the sink failed.
  bool flush();
  const std::string& text() const { return text_; }
  std::string take() { return std::move(text_); }

 private:
  void separate();

  std::string text_;
  std::ostream* sink_ = nullptr;
  int indent_ = 0;
  bool lineStarted_ = false;
  bool firstOnLine_ = true;
  std::uint32_t lastId_ = 0;
  std::uint32_t lastArrayId_ = 0;
};

}  // namespace hes::osgt
