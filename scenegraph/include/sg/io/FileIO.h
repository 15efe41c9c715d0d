#pragma once

#include <filesystem>
#include <string>
#include <variant>

#include "sg/io/Diagnostic.h"

namespace sg {

// Reads a whole file; the error names the file and what the system said. `limit` guards against
// feeding a multi-gigabyte file to a parser that holds it in memory.
std::variant<std::string, Diagnostic> readFileBytes(const std::filesystem::path& file,
                                                    std::uintmax_t limit = std::uintmax_t(4) << 30);

// The temporary twin of `file` in the same folder, with the same extension, so that a rename
// over the final name is atomic.
std::filesystem::path temporarySibling(const std::filesystem::path& file);

}  // namespace sg
