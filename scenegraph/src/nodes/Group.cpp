#include "sg/nodes/Group.h"

#include <algorithm>

namespace sg {

bool Group::removeChild(const Node* child) {
  auto it = std::find_if(children.begin(), children.end(),
                         [child](const ref_ptr<Node>& c) { return c.get() == child; });
  if (it == children.end()) return false;
  children.erase(it);
  return true;
}

}  // namespace sg
