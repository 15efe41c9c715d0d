#include "sg/visitors/ComputeBoundsVisitor.h"

#include "sg/nodes/Geometry.h"

namespace sg {

void ComputeBoundsVisitor::apply(const Geometry& geometry) {
  const BoundingBox& local = geometry.bound();
  if (!local.valid()) return;
  // The eight corners, so a rotation cannot shrink the box below its content.
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 corner((i & 1) ? local.max.x : local.min.x,
                            (i & 2) ? local.max.y : local.min.y,
                            (i & 4) ? local.max.z : local.min.z);
    bound.expandBy(glm::dvec3(matrix() * glm::dvec4(corner, 1.0)));
  }
}

BoundingBox computeBound(const Node& node) {
  ComputeBoundsVisitor visitor;
  node.accept(visitor);
  return visitor.bound;
}

}  // namespace sg
