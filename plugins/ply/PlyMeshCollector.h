#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <variant>
#include <vector>

#include "sg/core/ConstVisitor.h"

namespace ply {

// One indexed triangle mesh in world coordinates: what a PLY file can hold.
struct PlyMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;    // empty, or one per position
  std::vector<glm::vec4> colors;     // empty, or one per position
  std::vector<glm::vec2> texCoords;  // unit 0; empty, or one per position
  std::vector<std::uint32_t> triangles;
};

// Gathers every Geometry under a node (active Switch children only) with the matrices of the
// Transforms above it, and merges them into one PlyMesh. An attribute is kept only when every
// geometry has it, since a PLY vertex element has one layout for all vertices.
class PlyMeshCollector : public sg::ConstVisitor {
 public:
  using sg::ConstVisitor::apply;
  void apply(const sg::Group& group) override;
  void apply(const sg::Transform& transform) override;
  void apply(const sg::Geometry& geometry) override;

  // The merged mesh, or why it cannot be written (no geometry, an inconsistent one).
  std::variant<PlyMesh, std::string> merge() const;

 private:
  struct Piece {
    const sg::Geometry* geometry;
    glm::dmat4 matrix;
  };
  std::vector<Piece> pieces_;
  glm::dmat4 matrix_{1.0};
};

}  // namespace ply
