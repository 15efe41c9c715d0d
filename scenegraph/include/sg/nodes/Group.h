#pragma once

#include <cstddef>
#include <vector>

#include "sg/nodes/Node.h"

namespace sg {

class Group : public Inherit<Node, Group> {
 public:
  std::vector<ref_ptr<Node>> children;

  void addChild(ref_ptr<Node> child) { children.push_back(std::move(child)); }
  bool removeChild(const Node* child);
  std::size_t numChildren() const { return children.size(); }
};

}  // namespace sg
