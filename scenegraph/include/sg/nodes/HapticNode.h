#pragma once

#include "sg/nodes/Group.h"
#include "sg/nodes/TissueMaterial.h"

namespace sg {

// A group whose geometry can be touched; it carries the tissue material the force model uses.
class HapticNode : public Inherit<Group, HapticNode> {
 public:
  TissueMaterial material;
};

}  // namespace sg
