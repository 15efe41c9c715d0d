#include "sg/visitors/AccumulatingVisitor.h"

#include "sg/nodes/Group.h"
#include "sg/nodes/Transform.h"

namespace sg {

void AccumulatingVisitor::apply(const Group& group) {
  traverse(group);
}

void AccumulatingVisitor::apply(const Transform& transform) {
  const glm::dmat4 saved = matrix_;
  matrix_ = matrix_ * transform.matrix;
  traverse(transform);
  matrix_ = saved;
}

}  // namespace sg
