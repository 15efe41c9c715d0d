#pragma once

#include <exception>
#include <filesystem>
#include <string>
#include <variant>

#include "sg/io/Diagnostic.h"
#include "sg/io/ReadResult.h"

namespace sg {

// Reads a whole file; the error names the file and what the system said. `limit` guards against
// feeding a multi-gigabyte file to a parser that holds it in memory.
std::variant<std::string, Diagnostic> readFileBytes(const std::filesystem::path& file,
                                                    std::uintmax_t limit = std::uintmax_t(4) << 30);

// The readNode of a plugin whose parser works on bytes in memory: a missing file is NotFound, an
// unreadable one an error naming it, and `parse(bytes, fileName)` gives the result. Nothing the
// parser throws escapes (exceptions never cross the plugin boundary).
template <class Result, class Parse>
Result parseFile(const std::filesystem::path& file, Parse&& parse) {
  const std::string name = file.string();
  try {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return Result::notFound(name);
    auto bytes = readFileBytes(file);
    if (auto* error = std::get_if<Diagnostic>(&bytes)) return Result::failure(std::move(*error));
    return parse(std::get<std::string>(bytes), name);
  } catch (const std::exception& e) {
    return Result::failure(Diagnostic::inFile(name, std::string("cannot read: ") + e.what()));
  } catch (...) {
    return Result::failure(Diagnostic::inFile(name, "cannot read: unexpected failure"));
  }
}

// The temporary twin of `file` in the same folder, with the same extension, so that a rename
// over the final name is atomic.
std::filesystem::path temporarySibling(const std::filesystem::path& file);

}  // namespace sg
