#include "sg/nodes/Geometry.h"

#include <string>

namespace sg {

const BoundingBox& Geometry::bound() const {
  if (!boundValid_) {
    bound_ = BoundingBox{};
    for (const auto& v : vertices)
      bound_.expandBy(glm::dvec3(v));
    boundValid_ = true;
  }
  return bound_;
}

std::uint64_t Geometry::triangleCount() const {
  std::uint64_t total = 0;
  for (const auto& set : primitives)
    total += sg::triangleCount(set);
  return total;
}

namespace {

std::string checkLength(const char* what, std::size_t size, Binding binding, std::size_t vertices,
                        std::size_t sets) {
  std::size_t expected = 0;
  switch (binding) {
    case Binding::Off:
      return {};
    case Binding::Overall:
      expected = 1;
      break;
    case Binding::PerPrimitiveSet:
      expected = sets;
      break;
    case Binding::PerVertex:
      expected = vertices;
      break;
  }
  if (size == 0 || size == expected) return {};
  return std::string(what) + " array has " + std::to_string(size) + " entries, expected " +
         std::to_string(expected);
}

}  // namespace

std::string Geometry::validate() const {
  const std::size_t n = vertices.size();
  for (std::size_t s = 0; s < primitives.size(); ++s) {
    const auto& set = primitives[s];
    if (set.indexed()) {
      for (std::uint32_t index : set.indices)
        if (index >= n)
          return "primitive set " + std::to_string(s) + " uses vertex " + std::to_string(index) +
                 " of " + std::to_string(n);
    } else if (std::uint64_t(set.first) + set.count > n) {
      return "primitive set " + std::to_string(s) + " draws past the " + std::to_string(n) +
             " vertices";
    }
  }
  const std::size_t sets = primitives.size();
  if (auto e = checkLength("normal", normals.size(), normalBinding, n, sets); !e.empty()) return e;
  if (auto e = checkLength("colour", colors.size(), colorBinding, n, sets); !e.empty()) return e;
  if (!tangents.empty() && tangents.size() != n) return "tangent array does not match vertices";
  for (std::size_t u = 0; u < texCoords.size(); ++u)
    if (!texCoords[u].empty() && texCoords[u].size() != n)
      return "texture coordinate array " + std::to_string(u) + " does not match vertices";
  return {};
}

}  // namespace sg
