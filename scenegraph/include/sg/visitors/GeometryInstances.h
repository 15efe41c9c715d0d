#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "sg/nodes/Geometry.h"
#include "sg/visitors/AccumulatingVisitor.h"

namespace sg {

// A geometry as it appears in a scene: one occurrence of it and the matrix from its local
// coordinates to the root's. A geometry shared under two transforms appears twice.
struct GeometryInstance {
  const Geometry* geometry = nullptr;
  glm::dmat4 matrix{1.0};
};

// Every geometry under a node, in traversal order, with its accumulated transform. Writers of
// single-mesh formats (PLY, STL) flatten a scene with it.
class GeometryInstanceVisitor : public AccumulatingVisitor {
 public:
  using AccumulatingVisitor::AccumulatingVisitor;
  using AccumulatingVisitor::apply;

  void apply(const Geometry& geometry) override;

  std::vector<GeometryInstance> instances;
};

std::vector<GeometryInstance> collectGeometryInstances(
    const Node& node, TraversalMode mode = TraversalMode::ActiveChildren);

// The matrix that carries normals with `matrix`: the inverse transpose of its upper 3x3 (the
// 3x3 itself when it is singular).
glm::dmat3 normalMatrix(const glm::dmat4& matrix);

}  // namespace sg
