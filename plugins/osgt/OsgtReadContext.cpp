#include "OsgtReadContext.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

namespace hes::osgt {

namespace {

constexpr std::size_t kMaxWarnings = 100;
constexpr int kMaxNesting = 200;

// OpenSceneGraph's field names are CamelCase words; its values are numbers, strings and
// upper-case enum names. Texture fields are the exception, hence the list.
bool looksLikeFieldName(std::string_view word) {
  static constexpr std::string_view kUpperCaseFields[] = {"WRAP_S", "WRAP_T", "WRAP_R",
                                                          "MIN_FILTER", "MAG_FILTER"};
  for (std::string_view f : kUpperCaseFields)
    if (word == f) return true;
  if (word.empty() || !std::isupper(static_cast<unsigned char>(word.front()))) return false;
  for (char c : word)
    if (std::islower(static_cast<unsigned char>(c))) return true;
  return false;
}

}  // namespace

const double* OsgtUserValues::number(std::string_view name) const {
  for (const auto& [key, value] : values)
    if (key == name) return std::get_if<double>(&value);
  return nullptr;
}

const std::string* OsgtUserValues::text(std::string_view name) const {
  for (const auto& [key, value] : values)
    if (key == name) return std::get_if<std::string>(&value);
  return nullptr;
}

OsgtReadContext::OsgtReadContext(std::string_view text, std::string fileName,
                                 const sg::Options& opts)
    : tokens(text, fileName), options(opts) {
  folder = std::filesystem::path(fileName).parent_path();
  loadImages = opts.getBool("osgt.loadImages", true);
}

void OsgtReadContext::fail(const OsgtToken& at, std::string message) const {
  throw OsgtError(tokens.errorAt(at, std::move(message)));
}

void OsgtReadContext::warn(const OsgtToken& at, std::string message) {
  if (warnings_.size() < kMaxWarnings) {
    warnings_.push_back(tokens.errorAt(at, std::move(message)));
  } else if (suppressedWarnings_++ == 0) {
    warnings_.push_back(tokens.errorAt(at, "further warnings suppressed"));
  }
}

void OsgtReadContext::loadImageLater(sg::ref_ptr<sg::Image> image, std::filesystem::path path,
                                     const OsgtToken& at) {
  imageLoads_.start(std::move(image), std::move(path), tokens.errorAt(at, std::string()),
                    warnings_.size());
}

void OsgtReadContext::finishImageLoads() {
  auto failures = imageLoads_.finish();
  // From the last: each insertion leaves the places of the earlier ones as they were.
  for (auto it = failures.rbegin(); it != failures.rend(); ++it) {
    if (warnings_.size() >= kMaxWarnings) {
      if (suppressedWarnings_++ == 0) {
        it->second.message = "further warnings suppressed";
        warnings_.push_back(std::move(it->second));
      }
      continue;
    }
    const std::size_t index = std::min(it->first, warnings_.size());
    warnings_.insert(warnings_.begin() + std::ptrdiff_t(index), std::move(it->second));
  }
}

void OsgtReadContext::failAtEnd(const OsgtToken& token, std::string_view what) const {
  if (token.kind == OsgtToken::Kind::End)
    fail(token, "the file ends where " + std::string(what) +
                    " should follow: it is truncated or its braces are unbalanced");
}

OsgtToken OsgtReadContext::expectWord(std::string_view what) {
  OsgtToken token = tokens.next();
  failAtEnd(token, what);
  if (token.kind != OsgtToken::Kind::Word)
    fail(token, "expected " + std::string(what) + ", found " + token.describe());
  return token;
}

void OsgtReadContext::expectOpen(std::string_view what) {
  OsgtToken token = tokens.next();
  failAtEnd(token, "'{'");
  if (token.kind != OsgtToken::Kind::Open)
    fail(token, "expected '{' " + std::string(what) + ", found " + token.describe());
}

std::string OsgtReadContext::readString(std::string_view what) {
  OsgtToken token = tokens.next();
  failAtEnd(token, what);
  // OpenSceneGraph also accepts a string without quotes, up to the next white space.
  if (token.kind == OsgtToken::Kind::String) return std::move(token.string);
  if (token.kind == OsgtToken::Kind::Word) return std::string(token.word);
  fail(token, "expected " + std::string(what) + " (a quoted string), found " + token.describe());
}

double OsgtReadContext::readDouble(std::string_view what) {
  OsgtToken token = expectWord(what);
  std::string_view text = token.word;
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range)
    fail(token, "number " + token.describe() + " in " + std::string(what) + " is out of range");
  if (ec != std::errc() || ptr != text.data() + text.size())
    fail(token, "bad number " + token.describe() + " in " + std::string(what));
  if (!std::isfinite(value))
    fail(token, "non-finite number " + token.describe() + " in " + std::string(what));
  return value;
}

float OsgtReadContext::readFloat(std::string_view what) {
  OsgtToken token = tokens.peek();
  const double value = readDouble(what);
  // Anything below FLT_MAX plus half its last digit still rounds to a finite float.
  constexpr double kFloatLimit = 0x1.ffffffp+127;
  if (std::abs(value) >= kFloatLimit)
    fail(token,
         "number " + token.describe() + " in " + std::string(what) + " does not fit a float");
  return float(value);
}

std::int64_t OsgtReadContext::readInteger(std::string_view what) {
  OsgtToken token = expectWord(what);
  std::int64_t value = 0;
  auto [ptr, ec] = std::from_chars(token.word.data(), token.word.data() + token.word.size(), value);
  if (ec != std::errc() || ptr != token.word.data() + token.word.size())
    fail(token, "bad integer " + token.describe() + " in " + std::string(what));
  return value;
}

std::uint32_t OsgtReadContext::readUInt32(std::string_view what) {
  OsgtToken token = tokens.peek();
  const std::int64_t value = readInteger(what);
  if (value < 0 || value > std::int64_t(std::numeric_limits<std::uint32_t>::max()))
    fail(token, std::string(what) + " " + token.describe() + " is out of range");
  return std::uint32_t(value);
}

std::uint32_t OsgtReadContext::readHex(std::string_view what) {
  OsgtToken token = expectWord(what);
  std::string_view text = token.word;
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    text.remove_prefix(2);
    base = 16;
  }
  std::uint64_t value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  if (ec != std::errc() || ptr != text.data() + text.size() ||
      value > std::numeric_limits<std::uint32_t>::max())
    fail(token, "bad " + std::string(what) + " " + token.describe());
  return std::uint32_t(value);
}

bool OsgtReadContext::readBool(std::string_view what) {
  OsgtToken token = expectWord(what);
  if (token.word == "TRUE" || token.word == "true" || token.word == "1") return true;
  if (token.word == "FALSE" || token.word == "false" || token.word == "0") return false;
  fail(token, "expected TRUE or FALSE for " + std::string(what) + ", found " + token.describe());
}

std::uint32_t OsgtReadContext::readCount(std::string_view what, std::size_t bytesPerItem) {
  OsgtToken token = tokens.peek();
  const std::int64_t count = readInteger(what);
  if (count < 0) fail(token, "negative count " + token.describe() + " for " + std::string(what));
  // Each item takes at least bytesPerItem characters (a digit and a separator for a number).
  const std::size_t room = tokens.remainingBytes() / std::max<std::size_t>(bytesPerItem, 1) + 1;
  if (std::uint64_t(count) > room || count > std::numeric_limits<std::uint32_t>::max())
    fail(token, std::string(what) + " declares " + std::to_string(count) +
                    " elements, more than the " + std::to_string(tokens.remainingBytes()) +
                    " bytes left in the file can hold");
  return std::uint32_t(count);
}

bool OsgtReadContext::openListAfterCount(std::uint32_t count, std::string_view what) {
  if (count == 0 && tokens.peek().kind != OsgtToken::Kind::Open) return false;
  expectOpen(what);
  return true;
}

void OsgtReadContext::skipBlockBody(const OsgtToken& opener) {
  std::size_t depth = 1;
  while (true) {
    OsgtToken token = tokens.next();
    switch (token.kind) {
      case OsgtToken::Kind::Open:
        ++depth;
        break;
      case OsgtToken::Kind::Close:
        if (--depth == 0) return;
        break;
      case OsgtToken::Kind::End:
        fail(token, "unbalanced braces: the file ends inside the block that " + opener.describe() +
                        " at line " + std::to_string(opener.line) + " opened");
      default:
        break;
    }
  }
}

void OsgtReadContext::skipFieldValue() {
  while (true) {
    const OsgtToken& token = tokens.peek();
    switch (token.kind) {
      case OsgtToken::Kind::Close:
      case OsgtToken::Kind::End:
        return;
      case OsgtToken::Kind::Open: {
        OsgtToken opener = tokens.next();
        skipBlockBody(opener);
        break;
      }
      case OsgtToken::Kind::String:
        tokens.next();
        break;
      case OsgtToken::Kind::Word:
        if (looksLikeFieldName(token.word)) return;
        tokens.next();
        break;
    }
  }
}

bool OsgtReadContext::openOptionalObject(std::string_view what) {
  if (!readBool(what)) return false;
  expectOpen(what);
  return true;
}

void OsgtReadContext::finishBlock(const OsgtToken& opener) {
  while (true) {
    OsgtToken token = tokens.next();
    switch (token.kind) {
      case OsgtToken::Kind::Close:
        return;
      case OsgtToken::Kind::Open:
        skipBlockBody(token);
        break;
      case OsgtToken::Kind::End:
        fail(token, "unbalanced braces: the file ends inside " + opener.describe() +
                        " begun at line " + std::to_string(opener.line));
      default:
        break;
    }
  }
}

OsgtObjectHeader OsgtReadContext::beginObject(std::string_view what) {
  OsgtObjectHeader header;
  header.classToken = tokens.next();
  failAtEnd(header.classToken, "a class name for " + std::string(what));
  if (header.classToken.kind != OsgtToken::Kind::Word)
    fail(header.classToken, "expected a class name for " + std::string(what) + ", found " +
                                header.classToken.describe());
  expectOpen("after " + header.classToken.describe());
  if (tokens.peek().isWord("UniqueID")) {
    tokens.next();
    header.id = readUInt32("UniqueID");
  }
  return header;
}

const OsgtShared* OsgtReadContext::findShared(const OsgtObjectHeader& header) {
  if (!header.id) return nullptr;
  if (open_.count(*header.id))
    fail(header.classToken,
         "UniqueID " + std::to_string(*header.id) + " refers to an object that contains it");
  auto it = shared_.find(*header.id);
  if (it != shared_.end()) return &it->second;
  open_.insert(*header.id);
  return nullptr;
}

void OsgtReadContext::define(const OsgtObjectHeader& header, OsgtShared value) {
  if (!header.id) return;
  open_.erase(*header.id);
  shared_.emplace(*header.id, std::move(value));
}

void OsgtReadContext::skipUnknownObject(const OsgtObjectHeader& header, std::string_view where) {
  warn(header.classToken, "unsupported class " + std::string(header.className()) + " in " +
                              std::string(where) + " skipped");
  finishBlock(header.classToken);
  define(header, std::monostate{});
}

OsgtReadContext::Nesting::Nesting(OsgtReadContext& context, const OsgtToken& at)
    : context_(context) {
  if (++context_.depth_ > kMaxNesting) {
    --context_.depth_;
    context_.fail(at, "objects nested more than " + std::to_string(kMaxNesting) + " deep");
  }
}

}  // namespace hes::osgt
