#pragma once

#include <array>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sg/core/ConstVisitor.h"
#include "sg/io/Diagnostic.h"

namespace hes::stl {

// Every triangle under a node in the node's coordinates: transforms applied, every primitive
// mode split into triangles, one entry per geometry (an ASCII solid each).
class StlTriangleCollector : public sg::ConstVisitor {
 public:
  struct Solid {
    std::string name;
    std::vector<std::array<glm::vec3, 3>> triangles;
  };

  using sg::ConstVisitor::apply;
  void apply(const sg::Group& group) override;
  void apply(const sg::Transform& transform) override;
  void apply(const sg::Geometry& geometry) override;

  std::vector<Solid> solids;
  std::uint64_t triangleCount = 0;
  // Set at the first geometry that cannot be written (an index past its vertices, a NaN).
  std::optional<std::string> problem;

 private:
  glm::dmat4 matrix_{1.0};
};

}  // namespace hes::stl
