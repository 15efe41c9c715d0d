#include "pipeline/io/MetaImageHeader.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "sg/io/TextScanner.h"

namespace hes::pipeline {

namespace {

struct ElementInfo {
  MetaElementType type;
  std::string_view name;
  std::size_t size;
};

constexpr std::array<ElementInfo, 8> kElements{{
    {MetaElementType::UChar, "MET_UCHAR", 1},
    {MetaElementType::Char, "MET_CHAR", 1},
    {MetaElementType::UShort, "MET_USHORT", 2},
    {MetaElementType::Short, "MET_SHORT", 2},
    {MetaElementType::UInt, "MET_UINT", 4},
    {MetaElementType::Int, "MET_INT", 4},
    {MetaElementType::Float, "MET_FLOAT", 4},
    {MetaElementType::Double, "MET_DOUBLE", 8},
}};

// One "Key = Value" line, kept until the whole header is known because NDims decides how many
// numbers the other keys hold.
struct Field {
  std::string_view value;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back()))
    s.remove_suffix(1);
  return s;
}

bool isKeyChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && isBlank(s[i]))
      ++i;
    const std::size_t start = i;
    while (i < s.size() && !isBlank(s[i]))
      ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& fileName) : text_(text), file_(fileName) {}

  std::variant<MetaImageHeader, sg::Diagnostic> parse();

 private:
  sg::Diagnostic error(const Field& f, const std::string& message) const {
    return sg::Diagnostic::at(file_, f.line, f.column, message);
  }
  const Field* find(std::initializer_list<std::string_view> names) const {
    for (auto name : names) {
      auto it = fields_.find(name);
      if (it != fields_.end()) return &it->second;
    }
    return nullptr;
  }
  std::optional<sg::Diagnostic> numbers(const Field& f, std::string_view key, std::size_t count,
                                        std::vector<double>& out) const;
  std::optional<sg::Diagnostic> boolean(const Field& f, std::string_view key, bool& out) const;
  std::optional<sg::Diagnostic> interpret(MetaImageHeader& h, std::uint32_t endLine) const;

  std::string_view text_;
  std::string file_;
  std::map<std::string_view, Field, std::less<>> fields_;
};

std::optional<sg::Diagnostic> HeaderParser::numbers(const Field& f, std::string_view key,
                                                    std::size_t count,
                                                    std::vector<double>& out) const {
  const auto list = words(f.value);
  if (list.size() != count)
    return error(f, std::string(key) + " needs " + std::to_string(count) + " numbers, found " +
                        std::to_string(list.size()));
  out.clear();
  for (auto w : list) {
    double v = 0.0;
    auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || end != w.data() + w.size())
      return error(f, std::string(key) + ": '" + std::string(w) + "' is not a number");
    if (!std::isfinite(v))
      return error(f, std::string(key) + ": '" + std::string(w) + "' is not a finite number");
    out.push_back(v);
  }
  return std::nullopt;
}

std::optional<sg::Diagnostic> HeaderParser::boolean(const Field& f, std::string_view key,
                                                    bool& out) const {
  const std::string_view v = f.value;
  if (v == "True" || v == "true" || v == "TRUE" || v == "1") {
    out = true;
  } else if (v == "False" || v == "false" || v == "FALSE" || v == "0") {
    out = false;
  } else {
    return error(f, std::string(key) + " must be True or False, not '" + std::string(v) + "'");
  }
  return std::nullopt;
}

std::optional<sg::Diagnostic> HeaderParser::interpret(MetaImageHeader& h,
                                                      std::uint32_t endLine) const {
  const Field endOfHeader{{}, endLine, 1};
  if (const Field* f = find({"ObjectType"}); f && f->value != "Image")
    return error(*f, "ObjectType '" + std::string(f->value) + "' is not an Image");

  const Field* nd = find({"NDims"});
  if (!nd) return error(endOfHeader, "missing key NDims");
  if (nd->value == "3") {
    h.nDims = 3;
  } else if (nd->value == "2") {
    h.nDims = 2;
  } else {
    return error(*nd, "NDims must be 2 or 3, not '" + std::string(nd->value) + "'");
  }
  const std::size_t n = std::size_t(h.nDims);
  std::vector<double> v;

  const Field* ds = find({"DimSize"});
  if (!ds) return error(endOfHeader, "missing key DimSize");
  {
    const auto list = words(ds->value);
    if (list.size() != n)
      return error(*ds, "DimSize needs " + std::to_string(n) + " numbers, found " +
                            std::to_string(list.size()));
    h.geometry.dims = glm::ivec3(1);
    for (std::size_t i = 0; i < n; ++i) {
      std::int64_t d = 0;
      auto [end, ec] = std::from_chars(list[i].data(), list[i].data() + list[i].size(), d);
      if (ec != std::errc() || end != list[i].data() + list[i].size())
        return error(*ds, "DimSize: '" + std::string(list[i]) + "' is not a whole number");
      if (d <= 0 || d > std::numeric_limits<int>::max())
        return error(*ds, "DimSize: " + std::to_string(d) + " is not a valid size");
      h.geometry.dims[int(i)] = int(d);
    }
  }

  h.geometry.spacing = glm::dvec3(1.0);
  if (const Field* f = find({"ElementSpacing"})) {
    if (auto e = numbers(*f, "ElementSpacing", n, v)) return e;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(v[i] > 0.0)) return error(*f, "ElementSpacing must be positive");
      h.geometry.spacing[int(i)] = v[i];
    }
  }

  h.geometry.origin = glm::dvec3(0.0);
  if (const Field* f = find({"Offset", "Origin", "Position"})) {
    if (auto e = numbers(*f, "Offset", n, v)) return e;
    for (std::size_t i = 0; i < n; ++i)
      h.geometry.origin[int(i)] = v[i];
  }

  // ITK writes the direction of axis i as numbers 3i..3i+2 (see itk::MetaImageIO), which is
  // the column-major layout of the direction matrix whose columns are the axes.
  h.geometry.direction = glm::dmat3(1.0);
  if (const Field* f = find({"TransformMatrix", "Rotation", "Orientation"})) {
    if (auto e = numbers(*f, "TransformMatrix", n * n, v)) return e;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        h.geometry.direction[int(i)][int(j)] = v[i * n + j];
    if (std::abs(glm::determinant(h.geometry.direction)) < 1e-6)
      return error(*f, "TransformMatrix is singular");
  }

  if (const Field* f = find({"ElementNumberOfChannels"}); f && f->value != "1")
    return error(*f, "ElementNumberOfChannels " + std::string(f->value) +
                         " is not supported (only scalar images)");

  bool binary = true;
  if (const Field* f = find({"BinaryData"})) {
    if (auto e = boolean(*f, "BinaryData", binary)) return e;
    if (!binary) return error(*f, "ASCII data (BinaryData = False) is not supported");
  }
  if (const Field* f = find({"BinaryDataByteOrderMSB", "ElementByteOrderMSB"}))
    if (auto e = boolean(*f, "BinaryDataByteOrderMSB", h.byteOrderMSB)) return e;
  if (const Field* f = find({"CompressedData"}))
    if (auto e = boolean(*f, "CompressedData", h.compressed)) return e;
  if (const Field* f = find({"CompressedDataSize"})) {
    std::uint64_t size = 0;
    auto [end, ec] = std::from_chars(f->value.data(), f->value.data() + f->value.size(), size);
    if (ec != std::errc() || end != f->value.data() + f->value.size())
      return error(*f, "CompressedDataSize '" + std::string(f->value) + "' is not a byte count");
    h.compressedDataSize = size;
  }
  if (const Field* f = find({"HeaderSize"})) {
    std::int64_t size = 0;
    auto [end, ec] = std::from_chars(f->value.data(), f->value.data() + f->value.size(), size);
    if (ec != std::errc() || end != f->value.data() + f->value.size() || size < -1)
      return error(*f, "HeaderSize '" + std::string(f->value) + "' is not a byte count");
    h.headerSize = size;
  }

  const Field* et = find({"ElementType"});
  if (!et) return error(endOfHeader, "missing key ElementType");
  bool known = false;
  for (const auto& e : kElements) {
    if (e.name == et->value) {
      h.elementType = e.type;
      known = true;
    }
  }
  if (!known)
    return error(*et, "unknown or unsupported ElementType '" + std::string(et->value) + "'");

  if (const Field* m = find({"Modality"})) {
    // Other and unknown values say nothing a stage could use; they are not errors.
    for (std::string_view name : {"CT", "MR", "NM", "US"})
      if (m->value == "MET_MOD_" + std::string(name)) h.modality = std::string(name);
  }

  const Field* df = find({"ElementDataFile"});
  h.dataFile = std::string(df->value);
  h.dataFileLine = df->line;
  if (h.dataFile.empty()) return error(*df, "ElementDataFile names no file");
  if (h.dataFile == "LIST" || words(df->value).size() > 1)
    return error(*df, "ElementDataFile '" + h.dataFile +
                          "': lists of slice files are not supported (one LOCAL or file only)");
  return std::nullopt;
}

std::variant<MetaImageHeader, sg::Diagnostic> HeaderParser::parse() {
  sg::TextScanner scanner(text_, file_);
  while (scanner.offset() < text_.size()) {
    const std::uint32_t lineNumber = scanner.lineNumber();
    const std::string_view raw = scanner.line();
    for (char c : raw) {
      const auto u = static_cast<unsigned char>(c);
      if ((u < 0x20 && c != '\t' && c != '\r') || u == 0x7f)
        return sg::Diagnostic::at(file_, lineNumber, 1,
                                  "binary data where a MetaImage header line was expected");
    }
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    const std::size_t eq = line.find('=');
    const std::string_view key = trim(line.substr(0, eq == std::string_view::npos ? 0 : eq));
    bool validKey = eq != std::string_view::npos && !key.empty();
    for (char c : key)
      validKey = validKey && isKeyChar(c);
    if (!validKey)
      return sg::Diagnostic::at(
          file_, lineNumber, 1,
          "expected 'Key = Value', found '" + std::string(line.substr(0, 40)) + "'");
    const std::string_view value = trim(line.substr(eq + 1));
    const auto column = std::uint32_t(value.data() - raw.data()) + 1;
    if (fields_.count(key))
      return sg::Diagnostic::at(file_, lineNumber, 1, "key " + std::string(key) + " given twice");
    fields_.emplace(key, Field{value, lineNumber, column});
    if (key == "ElementDataFile") {
      MetaImageHeader h;
      h.dataOffset = scanner.offset();
      if (auto e = interpret(h, lineNumber)) return *e;
      return h;
    }
  }
  return sg::Diagnostic::at(file_, scanner.lineNumber(), 1,
                            fields_.empty() ? "empty file, not a MetaImage header"
                                            : "missing key ElementDataFile (header ends here)");
}

}  // namespace

std::size_t elementSize(MetaElementType type) {
  for (const auto& e : kElements)
    if (e.type == type) return e.size;
  return 0;
}

std::string_view elementTypeName(MetaElementType type) {
  for (const auto& e : kElements)
    if (e.type == type) return e.name;
  return "MET_OTHER";
}

bool isFloatingPoint(MetaElementType type) {
  return type == MetaElementType::Float || type == MetaElementType::Double;
}

std::variant<MetaImageHeader, sg::Diagnostic> parseMetaImageHeader(std::string_view text,
                                                                   const std::string& fileName) {
  try {
    return HeaderParser(text, fileName).parse();
  } catch (const std::exception& e) {
    return sg::Diagnostic::inFile(fileName, std::string("cannot parse header: ") + e.what());
  }
}

}  // namespace hes::pipeline
