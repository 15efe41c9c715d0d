#include "StlReader.h"

#include <exception>
#include <new>

#include "StlAsciiReader.h"
#include "StlBinaryReader.h"
#include "sg/nodes/Node.h"

namespace hes::stl {

namespace {

bool startsWithSolid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() &&
         (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' || bytes[i] == '\n'))
    ++i;
  // Some exporters write SOLID; TextScanner's keywords are matched without case too.
  const std::string_view word = bytes.substr(i, 5);
  if (word.size() != 5) return false;
  for (std::size_t k = 0; k < 5; ++k)
    if ((word[k] | 0x20) != "solid"[k]) return false;
  return true;
}

// Many binary exporters (VTK, SolidWorks, ...) put "solid" at the start of the 80-byte header, so
// "starts with solid" alone is not ASCII: a file whose size is exactly what its facet count says
// is binary whatever its first bytes are. Otherwise "solid" means ASCII, and anything else binary.
bool isBinary(std::string_view bytes) {
  if (bytes.size() >= kBinaryHeaderBytes) {
    const std::uint64_t count = binaryFacetCount(bytes);
    if (bytes.size() == kBinaryHeaderBytes + count * kBinaryFacetBytes) return true;
  }
  return !startsWithSolid(bytes);
}

}  // namespace

sg::NodeResult readStl(std::string_view bytes, const std::string& fileName,
                       const sg::Options& options) {
  try {
    const bool weld = options.getBool("stl.weld", false);
    return isBinary(bytes) ? readStlBinary(bytes, fileName, weld)
                           : readStlAscii(bytes, fileName, weld);
  } catch (const std::bad_alloc&) {
    return sg::NodeResult::failure(sg::Diagnostic::inFile(fileName, "out of memory"));
  } catch (const std::exception& e) {
    return sg::NodeResult::failure(
        sg::Diagnostic::inFile(fileName, std::string("cannot read STL: ") + e.what()));
  }
}

}  // namespace hes::stl
