#include "PlyHeader.h"

#include <charconv>
#include <optional>

#include "sg/io/TextScanner.h"

namespace hes::ply {

namespace {

struct Word {
  std::string_view text;
  std::uint32_t column = 1;
};

// Header lines are split on blanks only; the TextScanner has already cut the file into lines.
std::vector<Word> splitWords(std::string_view line) {
  std::vector<Word> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
      ++i;
    if (i > start) words.push_back({line.substr(start, i - start), std::uint32_t(start + 1)});
  }
  return words;
}

// A header word quoted for a message: printable ASCII only and short, because a binary file
// fed to the reader puts arbitrary bytes here.
std::string quote(std::string_view text) {
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c < 0x7f) ? char(c) : '?';
  }
  if (text.size() > 40) out += "...";
  return out + "'";
}

std::string restOfLine(std::string_view line, const Word& keyword) {
  std::size_t start = keyword.column - 1 + keyword.text.size();
  if (start < line.size() && (line[start] == ' ' || line[start] == '\t')) ++start;
  std::string_view rest = line.substr(std::min(start, line.size()));
  while (!rest.empty() && rest.back() == '\r')
    rest.remove_suffix(1);
  return std::string(rest);
}

class HeaderParser {
 public:
  HeaderParser(std::string_view bytes, const std::string& fileName)
      : scanner_(bytes, fileName), bytes_(bytes), file_(fileName) {}

  std::variant<PlyHeader, sg::Diagnostic> run() {
    if (bytes_.empty()) return sg::Diagnostic::at(file_, 1, 1, "empty file, not a PLY file");
    const std::string_view magic = scanner_.line();
    if (magic != "ply")
      return sg::Diagnostic::at(file_, 1, 1, "not a PLY file: the first line must be 'ply'");
    while (true) {
      if (scanner_.offset() >= bytes_.size())
        return sg::Diagnostic::at(file_, scanner_.lineNumber(), 1,
                                  "the header ends without an 'end_header' line");
      line_ = scanner_.lineNumber();
      const std::string_view text = scanner_.line();
      const std::vector<Word> words = splitWords(text);
      if (words.empty()) continue;
      std::optional<sg::Diagnostic> error;
      const std::string_view keyword = words[0].text;
      if (keyword == "end_header") {
        if (words.size() != 1) return at(words[1], "unexpected text after 'end_header'");
        if (!haveFormat_) return at(words[0], "the header has no 'format' line");
        header_.bodyOffset = scanner_.offset();
        header_.bodyLine = scanner_.lineNumber();
        header_.endHeaderLine = line_;
        return std::move(header_);
      } else if (keyword == "comment" || keyword == "obj_info") {
        header_.comments.push_back(restOfLine(text, words[0]));
      } else if (keyword == "format") {
        error = parseFormat(words);
      } else if (keyword == "element") {
        error = parseElement(words);
      } else if (keyword == "property") {
        error = parseProperty(words);
      } else {
        error = at(words[0], "unexpected " + quote(keyword) + " in the PLY header");
      }
      if (error) return *error;
    }
  }

 private:
  sg::Diagnostic at(const Word& word, std::string message) const {
    return sg::Diagnostic::at(file_, line_, word.column, std::move(message));
  }

  std::optional<sg::Diagnostic> parseFormat(const std::vector<Word>& words) {
    if (haveFormat_) return at(words[0], "a second 'format' line");
    if (words.size() != 3)
      return at(words[0], "expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
    const std::string_view kind = words[1].text;
    if (kind == "ascii")
      header_.format = PlyFormat::Ascii;
    else if (kind == "binary_little_endian")
      header_.format = PlyFormat::BinaryLittleEndian;
    else if (kind == "binary_big_endian")
      header_.format = PlyFormat::BinaryBigEndian;
    else
      return at(words[1], "unknown PLY format " + quote(kind));
    const std::string_view version = words[2].text;
    double value = 0.0;
    auto [end, ec] = std::from_chars(version.data(), version.data() + version.size(), value);
    if (ec != std::errc() || end != version.data() + version.size() || value != 1.0)
      return at(words[2], "unsupported PLY version " + quote(version) + " (only 1.0 exists)");
    haveFormat_ = true;
    return std::nullopt;
  }

  std::optional<sg::Diagnostic> parseElement(const std::vector<Word>& words) {
    if (!haveFormat_) return at(words[0], "'element' before the 'format' line");
    if (words.size() != 3) return at(words[0], "expected 'element <name> <count>'");
    PlyElement element;
    element.name = std::string(words[1].text);
    const std::string_view count = words[2].text;
    auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), element.count);
    if (ec != std::errc() || end != count.data() + count.size())
      return at(words[2], "element count must be a non-negative integer, not " + quote(count));
    element.line = line_;
    element.countColumn = words[2].column;
    header_.elements.push_back(std::move(element));
    return std::nullopt;
  }

  std::optional<sg::Diagnostic> parseProperty(const std::vector<Word>& words) {
    if (header_.elements.empty()) return at(words[0], "'property' before any 'element'");
    PlyProperty property;
    property.line = line_;
    const Word* nameWord = nullptr;
    if (words.size() >= 2 && words[1].text == "list") {
      if (words.size() != 5)
        return at(words[0], "expected 'property list <count type> <item type> <name>'");
      const auto countType = parseScalarType(words[2].text);
      if (!countType) return at(words[2], "unknown property type " + quote(words[2].text));
      if (!isInteger(*countType))
        return at(words[2], "a list count must have an integer type, not " + quote(words[2].text));
      const auto itemType = parseScalarType(words[3].text);
      if (!itemType) return at(words[3], "unknown property type " + quote(words[3].text));
      property.isList = true;
      property.countType = *countType;
      property.type = *itemType;
      nameWord = &words[4];
    } else {
      if (words.size() != 3) return at(words[0], "expected 'property <type> <name>'");
      const auto type = parseScalarType(words[1].text);
      if (!type) return at(words[1], "unknown property type " + quote(words[1].text));
      property.type = *type;
      nameWord = &words[2];
    }
    property.name = std::string(nameWord->text);
    PlyElement& element = header_.elements.back();
    if (element.find(property.name) >= 0)
      return at(*nameWord,
                "element '" + element.name + "' already has a property " + quote(property.name));
    element.properties.push_back(std::move(property));
    return std::nullopt;
  }

  sg::TextScanner scanner_;
  std::string_view bytes_;
  const std::string& file_;
  PlyHeader header_;
  bool haveFormat_ = false;
  std::uint32_t line_ = 1;
};

}  // namespace

int PlyElement::find(std::string_view propertyName) const {
  for (std::size_t i = 0; i < properties.size(); ++i)
    if (properties[i].name == propertyName) return int(i);
  return -1;
}

int PlyHeader::find(std::string_view elementName) const {
  for (std::size_t i = 0; i < elements.size(); ++i)
    if (elements[i].name == elementName) return int(i);
  return -1;
}

std::variant<PlyHeader, sg::Diagnostic> PlyHeader::parse(std::string_view bytes,
                                                         const std::string& fileName) {
  return HeaderParser(bytes, fileName).run();
}

}  // namespace hes::ply
