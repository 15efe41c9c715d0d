#include "sg/visitors/GeometryInstances.h"

#include "sg/nodes/Group.h"
#include "sg/nodes/Transform.h"

namespace sg {

void GeometryInstanceVisitor::apply(const Group& group) {
  traverse(group);
}

void GeometryInstanceVisitor::apply(const Transform& transform) {
  const glm::dmat4 saved = matrix_;
  matrix_ = matrix_ * transform.matrix;
  traverse(transform);
  matrix_ = saved;
}

void GeometryInstanceVisitor::apply(const Geometry& geometry) {
  instances.push_back(GeometryInstance{&geometry, matrix_});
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
