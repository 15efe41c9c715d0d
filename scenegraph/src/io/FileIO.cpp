#include "sg/io/FileIO.h"

#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace sg {

std::variant<std::string, Diagnostic> readFileBytes(const std::filesystem::path& file,
                                                    std::uintmax_t limit) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    return Diagnostic::inFile(file.string(), "is a folder, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    return Diagnostic::inFile(file.string(), std::string("cannot open: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) return Diagnostic::inFile(file.string(), "cannot determine its size");
  if (std::uintmax_t(size) > limit)
    return Diagnostic::inFile(
        file.string(), "is larger than the " + std::to_string(limit) + " bytes a reader accepts");
  in.seekg(0, std::ios::beg);
  std::string bytes(std::size_t(size), '\0');
  if (size > 0 && !in.read(bytes.data(), size))
    return Diagnostic::inFile(file.string(), "read failed");
  return bytes;
}

std::filesystem::path temporarySibling(const std::filesystem::path& file) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path tmp = file.parent_path();
  tmp /= "." + file.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter.fetch_add(1)) + file.extension().string();
  return tmp;
}

}  // namespace sg
