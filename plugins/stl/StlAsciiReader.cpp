#include "StlAsciiReader.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "StlMeshBuilder.h"
#include "sg/io/TextScanner.h"
#include "sg/nodes/Group.h"

namespace hes::stl {

namespace {

bool keywordIs(std::string_view token, std::string_view keyword) {
  if (token.size() != keyword.size()) return false;
  for (std::size_t i = 0; i < token.size(); ++i) {
    char c = token[i];
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    if (c != keyword[i]) return false;
  }
  return true;
}

std::string shown(std::string_view token) {
  constexpr std::size_t kMax = 40;
  std::string out;
  for (char c : token.substr(0, kMax))
    out += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (token.size() > kMax) out += "...";
  return "'" + out + "'";
}

// One parse of one file; members keep the cursor and the facet count for messages.
class AsciiParser {
 public:
  AsciiParser(std::string_view text, const std::string& fileName, bool weld)
      : scanner_(text, fileName), builder_(weld) {}

  sg::NodeResult parse() {
    while (!scanner_.atEnd()) {
      const std::string_view t = scanner_.token();
      if (!keywordIs(t, "solid")) {
        if (solids_ > 0) {
          // Some exporters leave padding or a trailer after the last solid; keep what was read.
          warnings_.push_back(
              scanner_.errorAtToken("text after the last 'endsolid' ignored: " + shown(t)));
          break;
        }
        return fail(scanner_.errorAtToken("expected 'solid', found " + shown(t)));
      }
      if (auto error = parseSolid()) return fail(std::move(*error));
      ++solids_;
    }
    if (solids_ == 0)
      return fail(scanner_.errorHere("empty file: an ASCII STL starts with 'solid'"));
    return sg::NodeResult::loaded(builder_.finish(), std::move(warnings_));
  }

 private:
  sg::NodeResult fail(sg::Diagnostic d) {
    return sg::NodeResult::failure(std::move(d), std::move(warnings_));
  }

  std::optional<sg::Diagnostic> expect(std::string_view keyword, std::string_view inside) {
    const std::string_view t = scanner_.token();
    if (keywordIs(t, keyword)) return std::nullopt;
    if (t.empty())
      return scanner_.errorHere("file ends " + std::string(inside) + ": expected '" +
                                std::string(keyword) + "' (truncated file?)");
    return scanner_.errorAtToken("expected '" + std::string(keyword) + "' " + std::string(inside) +
                                 ", found " + shown(t));
  }

  // The words after `solid` or `endsolid` on the same line. Stops at a keyword, for files
  // written on a single line.
  std::string nameOnThisLine() {
    std::string name;
    const std::uint32_t line = scanner_.lineNumber();
    for (;;) {
      scanner_.skipWhitespace();
      if (scanner_.lineNumber() != line) break;
      const std::string_view next = scanner_.peekToken();
      if (next.empty() || keywordIs(next, "facet") || keywordIs(next, "endsolid") ||
          keywordIs(next, "solid"))
        break;
      if (!name.empty()) name += ' ';
      name += scanner_.token();
    }
    return name;
  }

  std::optional<sg::Diagnostic> parseSolid() {
    builder_.beginSolid(nameOnThisLine());
    for (;;) {
      const std::string_view t = scanner_.token();
      if (keywordIs(t, "endsolid")) {
        nameOnThisLine();  // the name repeated, if any
        builder_.endSolid();
        return std::nullopt;
      }
      if (t.empty()) return scanner_.errorHere("file ends before 'endsolid' (truncated file?)");
      if (!keywordIs(t, "facet"))
        return scanner_.errorAtToken("expected 'facet' or 'endsolid', found " + shown(t));
      if (auto error = parseFacet()) return error;
    }
  }

  std::optional<sg::Diagnostic> parseFacet() {
    glm::vec3 normal(0.0f);
    if (keywordIs(scanner_.peekToken(), "normal")) {
      scanner_.token();
      if (auto error = readNormal(normal)) return error;
    }
    if (auto error = expect("outer", "in a facet")) return error;
    if (auto error = expect("loop", "after 'outer'")) return error;
    corners_.clear();
    while (keywordIs(scanner_.peekToken(), "vertex")) {
      scanner_.token();
      glm::vec3 v;
      if (auto error = readCorner(v)) return error;
      corners_.push_back(v);
    }
    if (corners_.size() < 3) {
      if (scanner_.peekToken().empty())
        return scanner_.errorHere("file ends inside facet " + std::to_string(facets_ + 1) +
                                  ": expected 'vertex' (truncated file?)");
      scanner_.token();
      return scanner_.errorAtToken("facet " + std::to_string(facets_ + 1) + " has " +
                                   std::to_string(corners_.size()) +
                                   " vertices; a facet needs at least 3");
    }
    if (auto error = expect("endloop", "after the vertices of a facet")) return error;
    if (auto error = expect("endfacet", "after 'endloop'")) return error;
    triangles_ += corners_.size() - 2;
    if (triangles_ > kMaxTriangles)
      return scanner_.errorAtToken("more than " + std::to_string(kMaxTriangles) +
                                   " triangles: too large for one mesh");
    for (std::size_t i = 1; i + 1 < corners_.size(); ++i)
      builder_.addFacet(normal, corners_[0], corners_[i], corners_[i + 1]);
    ++facets_;
    return std::nullopt;
  }

  std::optional<sg::Diagnostic> readNormal(glm::vec3& n) { return readNumbers(n, "normal"); }
  std::optional<sg::Diagnostic> readCorner(glm::vec3& v) { return readNumbers(v, "vertex"); }

  std::optional<sg::Diagnostic> readNumbers(glm::vec3& v, const char* what) {
    for (int i = 0; i < 3; ++i) {
      lastToken_ = std::string(scanner_.peekToken());
      if (lastToken_.empty())
        return scanner_.errorHere("file ends inside facet " + std::to_string(facets_ + 1) +
                                  ": expected a " + what + " coordinate (truncated file?)");
      const std::optional<double> value = scanner_.number();
      if (!value)
        return scanner_.errorAtToken("facet " + std::to_string(facets_ + 1) + ": expected a " +
                                     what + " coordinate, found " + shown(lastToken_));
      // Beyond float's range is as unusable as NaN (and converting it would be undefined).
      const bool representable = std::abs(*value) <= double(std::numeric_limits<float>::max());
      v[i] = representable ? float(*value) : std::numeric_limits<float>::quiet_NaN();
      // A NaN normal is only a missing one (it gets recomputed); a NaN corner has no place.
      if (!representable && std::string_view(what) == "vertex")
        return scanner_.errorAtToken("facet " + std::to_string(facets_ + 1) +
                                     ": vertex coordinate " + shown(lastToken_) +
                                     " is not a finite number");
    }
    return std::nullopt;
  }

  // Three vertices per triangle must fit the 32-bit vertex indices.
  static constexpr std::uint64_t kMaxTriangles = std::numeric_limits<std::uint32_t>::max() / 3;

  sg::TextScanner scanner_;
  StlMeshBuilder builder_;
  std::vector<sg::Diagnostic> warnings_;
  std::vector<glm::vec3> corners_;
  std::string lastToken_;
  std::uint64_t facets_ = 0;
  std::uint64_t triangles_ = 0;
  int solids_ = 0;
};

}  // namespace

sg::NodeResult readStlAscii(std::string_view text, const std::string& fileName, bool weld) {
  return AsciiParser(text, fileName, weld).parse();
}

}  // namespace hes::stl
