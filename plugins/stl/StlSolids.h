#pragma once

#include <array>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sg/io/Diagnostic.h"
#include "sg/nodes/Node.h"

namespace hes::stl {

// Every triangle under a node in the node's coordinates: transforms applied, every primitive
// mode split into triangles, one solid per geometry (an ASCII solid each).
struct StlSolids {
  struct Solid {
    std::string name;
    std::vector<std::array<glm::vec3, 3>> triangles;
  };
  std::vector<Solid> solids;
  std::uint64_t triangleCount = 0;
  // Set at the first geometry that cannot be written (an index past its vertices, a NaN).
  std::optional<std::string> problem;
};

StlSolids collectSolids(const sg::Node& node);

}  // namespace hes::stl
