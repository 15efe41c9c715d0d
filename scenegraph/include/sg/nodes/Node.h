#pragma once

#include <cstdint>
#include <string>

#include "sg/core/Inherit.h"
#include "sg/core/Object.h"
#include "sg/core/ref_ptr.h"
#include "sg/state/StateSet.h"

namespace sg {

// Kept thin on purpose (the lesson of OpenSceneGraph's fat osg::Node): a name, a mask and an
// optional state set. Behaviour lives in visitors.
class Node : public Inherit<Object, Node> {
 public:
  Node();
  ~Node() override;

  std::string name;
  std::uint32_t nodeMask = 0xffffffffu;
  ref_ptr<StateSet> stateSet;

  // Creates the state set on first use.
  StateSet& getOrCreateStateSet();
};

}  // namespace sg
