#include "sg/core/ConstVisitor.h"

#include "sg/nodes/Camera.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"

namespace sg {

void ConstVisitor::apply(const Object&) {}
void ConstVisitor::apply(const Node& node) {
  apply(static_cast<const Object&>(node));
}
void ConstVisitor::apply(const Group& group) {
  apply(static_cast<const Node&>(group));
}
void ConstVisitor::apply(const Transform& transform) {
  apply(static_cast<const Group&>(transform));
}
void ConstVisitor::apply(const Switch& sw) {
  apply(static_cast<const Group&>(sw));
}
void ConstVisitor::apply(const Camera& camera) {
  apply(static_cast<const Group&>(camera));
}
void ConstVisitor::apply(const HapticNode& node) {
  apply(static_cast<const Group&>(node));
}
void ConstVisitor::apply(const Geometry& geometry) {
  apply(static_cast<const Node&>(geometry));
}

void ConstVisitor::traverse(const Group& group) {
  const auto* sw = dynamic_cast<const Switch*>(&group);
  const bool filter = sw && traversalMode == TraversalMode::ActiveChildren;
  for (std::size_t i = 0; i < group.children.size(); ++i) {
    if (filter && !sw->childEnabled(i)) continue;
    if (group.children[i]) group.children[i]->accept(*this);
  }
}

}  // namespace sg
