#pragma once

#include <vector>

#include "sg/nodes/Group.h"

namespace sg {

// A group whose children are individually on or off; visitors in ActiveChildren mode see only
// those that are on. A child without an entry in `values` is on.
class Switch : public Inherit<Group, Switch> {
 public:
  std::vector<bool> values;

  bool childEnabled(std::size_t index) const { return index >= values.size() || values[index]; }
  void addChild(ref_ptr<Node> child, bool enabled) {
    if (values.size() < children.size()) values.resize(children.size(), true);
    children.push_back(std::move(child));
    values.push_back(enabled);
  }
  void setAllChildren(bool enabled) { values.assign(children.size(), enabled); }
};

}  // namespace sg
