#pragma once

#include <cstdint>
#include <exception>
#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <variant>
#include <vector>

#include "OsgtImageLoader.h"
#include "OsgtNames.h"
#include "OsgtTokenizer.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"
#include "sg/io/Options.h"
#include "sg/nodes/Node.h"
#include "sg/nodes/PrimitiveSet.h"
#include "sg/state/Image.h"
#include "sg/state/Program.h"
#include "sg/state/StateSet.h"
#include "sg/state/Texture.h"
#include "sg/state/Uniform.h"

namespace hes::osgt {

// A parse error on its way up to readOsgt(), which turns it into a failed NodeResult. It never
// leaves the plugin.
class OsgtError : public std::exception {
 public:
  explicit OsgtError(sg::Diagnostic diagnostic) : diagnostic(std::move(diagnostic)) {}
  const char* what() const noexcept override { return diagnostic.message.c_str(); }
  sg::Diagnostic diagnostic;
};

// An osg::*Array as read, before the geometry decides what it means.
struct OsgtArray {
  ArrayType type;
  std::vector<float> values;  // elements * type.components
  std::optional<sg::Binding> binding;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::size_t size() const {
    return type.components ? values.size() / std::size_t(type.components) : 0;
  }
};

// The named values of an osg::DefaultUserDataContainer.
struct OsgtUserValues {
  std::vector<std::pair<std::string, std::variant<double, std::string>>> values;
  const double* number(std::string_view name) const;
  const std::string* text(std::string_view name) const;
};

struct OsgtPrimitiveSets {
  std::vector<sg::PrimitiveSet> sets;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

// What a UniqueID can stand for. A null pointer marks an object that was skipped, so that later
// references to it are skipped too.
using OsgtShared =
    std::variant<sg::ref_ptr<sg::Node>, sg::ref_ptr<sg::StateSet>, sg::ref_ptr<sg::Image>,
                 std::shared_ptr<const sg::Program>, std::shared_ptr<const sg::Shader>,
                 std::shared_ptr<const sg::Texture>, std::shared_ptr<const OsgtArray>,
                 std::shared_ptr<const OsgtPrimitiveSets>, std::shared_ptr<const sg::Uniform>,
                 std::shared_ptr<const OsgtUserValues>, std::shared_ptr<const glm::ivec4>,
                 std::shared_ptr<const sg::FaceCulling>, std::monostate>;

// The start of an object: `ClassName { UniqueID N`.
struct OsgtObjectHeader {
  OsgtToken classToken;
  std::optional<std::uint32_t> id;
  std::string_view className() const { return classToken.word; }
};

// State shared by the parts of the reader: the tokens, the UniqueID table, the warnings, and the
// small parsing steps every class needs.
class OsgtReadContext {
 public:
  OsgtReadContext(std::string_view text, std::string fileName, const sg::Options& options);

  OsgtTokenizer tokens;
  const sg::Options& options;
  std::filesystem::path folder;  // where relative image names are looked up
  bool loadImages = true;
  // Uniform element arrays by ArrayID, a numbering of its own beside UniqueID.
  std::unordered_map<std::uint32_t, std::shared_ptr<const std::vector<double>>> uniformArrays;

  [[noreturn]] void fail(const OsgtToken& at, std::string message) const;
  // Fails with the truncated-file message when `token` is the end of the file.
  void failAtEnd(const OsgtToken& token, std::string_view what) const;
  void warn(const OsgtToken& at, std::string message);
  std::vector<sg::Diagnostic> takeWarnings() { return std::move(warnings_); }

  // Starts decoding the image file `path` into `image` while parsing goes on; a failure is
  // reported at `at`, among the warnings where a decode done on the spot would have put it.
  void loadImageLater(sg::ref_ptr<sg::Image> image, std::filesystem::path path,
                      const OsgtToken& at);
  // Waits for the images started; call once the parse has succeeded.
  void finishImageLoads();

  OsgtToken expectWord(std::string_view what);
  void expectOpen(std::string_view what);
  std::string readString(std::string_view what);
  double readDouble(std::string_view what);
  float readFloat(std::string_view what);
  std::int64_t readInteger(std::string_view what);
  std::uint32_t readUInt32(std::string_view what);
  std::uint32_t readHex(std::string_view what);
  bool readBool(std::string_view what);
  // A declared element count; refuses one that the rest of the file could not hold, so no
  // allocation is ever sized by an unchecked number.
  std::uint32_t readCount(std::string_view what, std::size_t bytesPerItem = 2);
  // `{ ... }` around a list whose count may be zero: OpenSceneGraph omits the braces then.
  bool openListAfterCount(std::uint32_t count, std::string_view what);

  // Consumes tokens to the '}' that closes a block whose '{' was already read.
  void skipBlockBody(const OsgtToken& opener);
  // Consumes the value of an unknown field: everything up to the next field name or the '}'.
  void skipFieldValue();
  // Reads a TRUE/FALSE that introduces an optional `{ object }`; true if the block was opened.
  bool openOptionalObject(std::string_view what);
  // Reads up to and including the '}' closing a block; anything before it is skipped.
  void finishBlock(const OsgtToken& opener);

  OsgtObjectHeader beginObject(std::string_view what);
  // When the header names an object seen before, skips the rest of this block, sets `out` to it
  // (null when that object was skipped) and returns true.
  template <class T>
  bool reuse(const OsgtObjectHeader& header, T& out);
  void define(const OsgtObjectHeader& header, OsgtShared value);
  void skipUnknownObject(const OsgtObjectHeader& header, std::string_view where);

  // Guards the recursion of nested nodes against hostile nesting.
  class Nesting {
   public:
    Nesting(OsgtReadContext& context, const OsgtToken& at);
    ~Nesting() { --context_.depth_; }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;

   private:
    OsgtReadContext& context_;
  };

 private:
  const OsgtShared* findShared(const OsgtObjectHeader& header);

  std::vector<sg::Diagnostic> warnings_;
  std::size_t suppressedWarnings_ = 0;
  std::unordered_map<std::uint32_t, OsgtShared> shared_;
  std::unordered_set<std::uint32_t> open_;
  int depth_ = 0;
  OsgtImageLoader imageLoads_;  // last: its decodes finish before the rest goes
};

template <class T>
bool OsgtReadContext::reuse(const OsgtObjectHeader& header, T& out) {
  const OsgtShared* found = findShared(header);
  if (!found) return false;
  finishBlock(header.classToken);
  if (const T* value = std::get_if<T>(found))
    out = *value;
  else if (std::holds_alternative<std::monostate>(*found))
    out = T{};
  else
    fail(header.classToken, "UniqueID " + std::to_string(*header.id) + " names an object of " +
                                "another type than " + std::string(header.className()));
  return true;
}

}  // namespace hes::osgt
