#include "sg/visitors/ComputeBoundsVisitor.h"

#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Transform.h"

namespace sg {

void ComputeBoundsVisitor::apply(const Group& group) {
  traverse(group);
}

void ComputeBoundsVisitor::apply(const Transform& transform) {
  const glm::dmat4 saved = matrix_;
  matrix_ = matrix_ * transform.matrix;
  traverse(transform);
  matrix_ = saved;
}

void ComputeBoundsVisitor::apply(const Geometry& geometry) {
  const BoundingBox& local = geometry.bound();
  if (!local.valid()) return;
  // The eight corners, so a rotation cannot shrink the box below its content.
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 corner((i & 1) ? local.max.x : local.min.x,
                            (i & 2) ? local.max.y : local.min.y,
                            (i & 4) ? local.max.z : local.min.z);
    bound.expandBy(glm::dvec3(matrix_ * glm::dvec4(corner, 1.0)));
  }
}

BoundingBox computeBound(const Node& node) {
  ComputeBoundsVisitor visitor;
  node.accept(visitor);
  return visitor.bound;
}

}  // namespace sg
