#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "PlyScalarType.h"
#include "sg/io/Diagnostic.h"

namespace hes::ply {

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyProperty {
  std::string name;
  PlyScalarType type = PlyScalarType::Float32;  // of the value, or of each list item
  bool isList = false;
  PlyScalarType countType = PlyScalarType::UInt8;  // lists only
  std::uint32_t line = 0;                          // header line, for diagnostics
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  std::uint32_t line = 0;         // header line of "element ..."
  std::uint32_t countColumn = 0;  // where its count stands, for "count too large" errors

  // Index of the property with this name, or -1.
  int find(std::string_view propertyName) const;
};

// The text before the body: format, comments and the element/property declarations, in order.
class PlyHeader {
 public:
  // Reads the header at the start of `bytes`. Every error names the line and column.
  static std::variant<PlyHeader, sg::Diagnostic> parse(std::string_view bytes,
                                                       const std::string& fileName);

  PlyFormat format = PlyFormat::Ascii;
  std::vector<std::string> comments;  // "comment" and "obj_info" lines, without the keyword
  std::vector<PlyElement> elements;
  std::size_t bodyOffset = 0;  // first byte after the end_header line
  std::uint32_t bodyLine = 1;  // line number of that byte, for ASCII bodies
  std::uint32_t endHeaderLine = 0;

  // Index of the first element with this name, or -1.
  int find(std::string_view elementName) const;
};

}  // namespace hes::ply
