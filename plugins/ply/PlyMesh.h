#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <variant>
#include <vector>

#include "sg/nodes/Node.h"

namespace hes::ply {

// One indexed triangle mesh in world coordinates: what a PLY file can hold.
struct PlyMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;    // empty, or one per position
  std::vector<glm::vec4> colors;     // empty, or one per position
  std::vector<glm::vec2> texCoords;  // unit 0; empty, or one per position
  std::vector<std::uint32_t> triangles;
};

// Merges every Geometry under a node (active Switch children only), with the matrices of the
// Transforms above it, into one PlyMesh, or says why it cannot be written (no geometry, an
// inconsistent one). An attribute is kept only when every geometry has it, since a PLY vertex
// element has one layout for all vertices.
std::variant<PlyMesh, std::string> mergeMesh(const sg::Node& node);

}  // namespace hes::ply
