#pragma once

#include <numbers>

#include "sg/core/Visitor.h"

namespace sg {

class Geometry;

// Vertex normals as osgUtil::SmoothingVisitor (OpenSceneGraph 3.6.5) computes them.
// With a crease angle of pi: area-weighted face normals summed over vertices welded by exact
// position. With a smaller angle: vertices are first split wherever the faces meeting at an
// edge differ by more than the angle, so hard edges stay hard.
class SmoothingVisitor : public Visitor {
 public:
  explicit SmoothingVisitor(double creaseAngle = std::numbers::pi)
      : Visitor(TraversalMode::AllChildren), creaseAngle(creaseAngle) {}
  using Visitor::apply;

  void apply(Group& group) override;
  void apply(Geometry& geometry) override;

  double creaseAngle;
};

void smooth(Geometry& geometry, double creaseAngle = std::numbers::pi);

}  // namespace sg
