#include "sg/nodes/Node.h"

#include "sg/state/StateSet.h"

namespace sg {

Node::Node() = default;
Node::~Node() = default;

StateSet& Node::getOrCreateStateSet() {
  if (!stateSet) stateSet = StateSet::create();
  return *stateSet;
}

}  // namespace sg
