#pragma once

#include <glm/glm.hpp>

#include "sg/core/ConstVisitor.h"

namespace sg {

// A const visitor that walks every group and keeps the matrix from the current node's
// coordinates to the root's (the product of the Transforms above it). Subclasses handle the
// leaves they care about and read matrix() there.
class AccumulatingVisitor : public ConstVisitor {
 public:
  using ConstVisitor::apply;
  using ConstVisitor::ConstVisitor;

  void apply(const Group& group) override;
  void apply(const Transform& transform) override;

  const glm::dmat4& matrix() const { return matrix_; }

 private:
  glm::dmat4 matrix_{1.0};
};

}  // namespace sg
