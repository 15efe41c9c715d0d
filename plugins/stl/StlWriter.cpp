#include <bit>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <new>

#include "StlMeshBuilder.h"
#include "StlReader.h"
#include "StlSolids.h"
#include "sg/nodes/Node.h"

namespace hes::stl {

namespace {

// Must not start with "solid": readers that go by the first bytes would take it for ASCII.
constexpr char kHeader[] = "binary STL written by HES";

void appendU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    out.push_back(char((v >> (8 * i)) & 0xffu));
}

void appendVec3(std::string& out, const glm::vec3& v) {
  for (int i = 0; i < 3; ++i)
    appendU32(out, std::bit_cast<std::uint32_t>(v[i]));
}

std::string binaryStl(const StlSolids& collected) {
  std::string out(80, ' ');
  std::memcpy(out.data(), kHeader, sizeof(kHeader) - 1);
  out.reserve(84 + collected.triangleCount * 50);
  appendU32(out, std::uint32_t(collected.triangleCount));
  for (const auto& solid : collected.solids)
    for (const auto& t : solid.triangles) {
      appendVec3(out, triangleNormal(t[0], t[1], t[2]));
      for (const glm::vec3& v : t)
        appendVec3(out, v);
      out.append(2, '\0');
    }
  return out;
}

// Shortest text that reads back as the same float, so an ASCII round trip is exact.
void appendFloat(std::string& out, float v) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), v);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

void appendVec3Text(std::string& out, const glm::vec3& v) {
  for (int i = 0; i < 3; ++i) {
    out.push_back(' ');
    appendFloat(out, v[i]);
  }
  out.push_back('\n');
}

std::string solidName(const std::string& name) {
  std::string clean = name.empty() ? std::string("hes") : name;
  for (char& c : clean)
    if (c == '\n' || c == '\r') c = ' ';
  return clean;
}

std::string asciiStl(const StlSolids& collected) {
  std::string out;
  auto writeSolid = [&out](const StlSolids::Solid& solid) {
    const std::string name = solidName(solid.name);
    out += "solid " + name + "\n";
    for (const auto& t : solid.triangles) {
      out += "  facet normal";
      appendVec3Text(out, triangleNormal(t[0], t[1], t[2]));
      out += "    outer loop\n";
      for (const glm::vec3& v : t) {
        out += "      vertex";
        appendVec3Text(out, v);
      }
      out += "    endloop\n  endfacet\n";
    }
    out += "endsolid " + name + "\n";
  };
  for (const auto& solid : collected.solids)
    writeSolid(solid);
  // A file with no solid at all would not read back as STL.
  if (collected.solids.empty()) writeSolid({});
  return out;
}

}  // namespace

sg::WriteResult writeStl(const sg::Node& node, const std::filesystem::path& file,
                         const sg::Options& options) {
  const std::string name = file.string();
  try {
    const StlSolids collected = collectSolids(node);
    if (collected.problem)
      return sg::WriteResult::failure(
          sg::Diagnostic::inFile(name, "cannot write STL: " + *collected.problem));
    if (collected.triangleCount > std::numeric_limits<std::uint32_t>::max())
      return sg::WriteResult::failure(sg::Diagnostic::inFile(
          name, "cannot write STL: " + std::to_string(collected.triangleCount) +
                    " triangles is more than a binary STL can count"));
    const std::string bytes =
        options.getBool("stl.ascii", false) ? asciiStl(collected) : binaryStl(collected);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out)
      return sg::WriteResult::failure(sg::Diagnostic::inFile(
          name, std::string("cannot open for writing: ") + std::strerror(errno)));
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();
    if (!out)
      return sg::WriteResult::failure(
          sg::Diagnostic::inFile(name, std::string("write failed: ") + std::strerror(errno)));
    sg::WriteResult result = sg::WriteResult::written();
    if (collected.triangleCount == 0)
      result.warnings.push_back(
          sg::Diagnostic::inFile(name, "the scene has no triangles; wrote an empty STL"));
    return result;
  } catch (const std::bad_alloc&) {
    return sg::WriteResult::failure(sg::Diagnostic::inFile(name, "out of memory writing STL"));
  } catch (const std::exception& e) {
    return sg::WriteResult::failure(
        sg::Diagnostic::inFile(name, std::string("cannot write STL: ") + e.what()));
  }
}

}  // namespace hes::stl
