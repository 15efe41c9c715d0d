#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "sg/core/ConstVisitor.h"
#include "sg/math/BoundingBox.h"

namespace sg {

// The bound of a subtree in the coordinates of its root: transforms are applied to the corners
// of each geometry's local bound, switches honoured per the traversal mode.
class ComputeBoundsVisitor : public ConstVisitor {
 public:
  using ConstVisitor::apply;
  using ConstVisitor::ConstVisitor;

  void apply(const Group& group) override;
  void apply(const Transform& transform) override;
  void apply(const Geometry& geometry) override;

  BoundingBox bound;

 private:
  glm::dmat4 matrix_{1.0};
};

BoundingBox computeBound(const Node& node);

}  // namespace sg
