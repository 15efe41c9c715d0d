#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "sg/math/BoundingBox.h"
#include "sg/visitors/AccumulatingVisitor.h"

namespace sg {

// The bound of a subtree in the coordinates of its root: transforms are applied to the corners
// of each geometry's local bound, switches honoured per the traversal mode.
class ComputeBoundsVisitor : public AccumulatingVisitor {
 public:
  using AccumulatingVisitor::AccumulatingVisitor;
  using AccumulatingVisitor::apply;

  void apply(const Geometry& geometry) override;

  BoundingBox bound;
};

BoundingBox computeBound(const Node& node);

}  // namespace sg
