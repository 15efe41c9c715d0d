#include "sg/visitors/GeometryInstances.h"

namespace sg {

void GeometryInstanceVisitor::apply(const Geometry& geometry) {
  instances.push_back(GeometryInstance{&geometry, matrix()});
}

std::vector<GeometryInstance> collectGeometryInstances(const Node& node, TraversalMode mode) {
  GeometryInstanceVisitor visitor(mode);
  node.accept(visitor);
  return std::move(visitor.instances);
}

glm::dmat3 normalMatrix(const glm::dmat4& matrix) {
  const glm::dmat3 linear(matrix);
  // A singular matrix has no inverse; normals then simply follow it (and are renormalised).
  return glm::determinant(linear) != 0.0 ? glm::transpose(glm::inverse(linear)) : linear;
}

}  // namespace sg
