#include "StlTestFiles.h"

#include <bit>
#include <cstring>

#include "hes_test/SceneCompare.h"
#include "hes_test/TestEnvironment.h"

namespace stl_test {

namespace {
void appendFloat(std::string& out, float v) {
  const std::uint32_t u = std::bit_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i)
    out.push_back(char((u >> (8 * i)) & 0xffu));
}
}  // namespace

std::string binaryStl(const std::vector<Facet>& facets, const std::string& header) {
  std::string out(80, ' ');
  std::memcpy(out.data(), header.data(), std::min<std::size_t>(80, header.size()));
  const auto n = std::uint32_t(facets.size());
  for (int i = 0; i < 4; ++i)
    out.push_back(char((n >> (8 * i)) & 0xffu));
  for (const Facet& f : facets) {
    for (int i = 0; i < 3; ++i)
      appendFloat(out, f.normal[i]);
    for (const auto& c : f.corners)
      for (int i = 0; i < 3; ++i)
        appendFloat(out, c[i]);
    out.push_back(char(f.attribute & 0xff));
    out.push_back(char(f.attribute >> 8));
  }
  return out;
}

void putFloat(std::string& bytes, std::size_t offset, float value) {
  const std::uint32_t u = std::bit_cast<std::uint32_t>(value);
  for (int i = 0; i < 4; ++i)
    bytes[offset + std::size_t(i)] = char((u >> (8 * i)) & 0xffu);
}

std::filesystem::path liverStl() {
  return hes_test::sharedData() / "liver-surface-msml" / "LiverSurface.stl";
}

std::vector<std::array<glm::vec3, 3>> trianglesOf(const sg::ref_ptr<sg::Node>& root) {
  std::vector<std::array<glm::vec3, 3>> out;
  for (const auto& g : hes_test::collectGeometries(root))
    for (const auto& set : g->primitives)
      sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        out.push_back({g->vertices.at(a), g->vertices.at(b), g->vertices.at(c)});
      });
  return out;
}

}  // namespace stl_test
