#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "sg/core/ref_ptr.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Node.h"

namespace stl_test {

struct Facet {
  glm::vec3 normal;
  std::array<glm::vec3, 3> corners;
  std::uint16_t attribute = 0;
};

// A binary STL with the given header text (padded to 80 bytes) and facets.
std::string binaryStl(const std::vector<Facet>& facets, const std::string& header = "test");

// Overwrites the float at a byte offset (little endian), to plant NaNs.
void putFloat(std::string& bytes, std::size_t offset, float value);

std::filesystem::path liverStl();

// All triangles of a scene as corner triples, in traversal order.
std::vector<std::array<glm::vec3, 3>> trianglesOf(const sg::ref_ptr<sg::Node>& root);

}  // namespace stl_test
