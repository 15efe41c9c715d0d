#include "sg/core/Visitor.h"

#include "sg/nodes/Camera.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"

namespace sg {

void Visitor::apply(Object&) {}
void Visitor::apply(Node& node) {
  apply(static_cast<Object&>(node));
}
void Visitor::apply(Group& group) {
  apply(static_cast<Node&>(group));
}
void Visitor::apply(Transform& transform) {
  apply(static_cast<Group&>(transform));
}
void Visitor::apply(Switch& sw) {
  apply(static_cast<Group&>(sw));
}
void Visitor::apply(Camera& camera) {
  apply(static_cast<Group&>(camera));
}
void Visitor::apply(HapticNode& node) {
  apply(static_cast<Group&>(node));
}
void Visitor::apply(Geometry& geometry) {
  apply(static_cast<Node&>(geometry));
}

void Visitor::traverse(Group& group) {
  const auto* sw = dynamic_cast<const Switch*>(&group);
  const bool filter = sw && traversalMode == TraversalMode::ActiveChildren;
  for (std::size_t i = 0; i < group.children.size(); ++i) {
    if (filter && !sw->childEnabled(i)) continue;
    if (group.children[i]) group.children[i]->accept(*this);
  }
}

}  // namespace sg
