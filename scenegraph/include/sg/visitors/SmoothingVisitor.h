#pragma once

#include <numbers>

#include "sg/core/Visitor.h"

namespace sg {

class Geometry;

// Vertex normals as osgUtil::SmoothingVisitor (OpenSceneGraph 3.6.5) computes them, to the bit.
// Crease angle exactly pi: area-weighted face normals summed over vertices welded by exact
// position, then normalised; only the normal array changes (and a geometry without surface
// primitives is left alone). Any other angle: vertices are split wherever the faces at a vertex
// differ from its normal by more than half the angle, every per-vertex array (colours, tangents,
// texture coordinates) gets the copies appended, each primitive set with triangles becomes an
// indexed triangle list, and normals are unit face normals summed per vertex index.
// Triangles with an index past the vertex array are ignored.
class SmoothingVisitor : public Visitor {
 public:
  explicit SmoothingVisitor(double creaseAngle = std::numbers::pi)
      : Visitor(TraversalMode::AllChildren), creaseAngle(creaseAngle) {}
  using Visitor::apply;

  void apply(Group& group) override;
  void apply(Geometry& geometry) override;

  double creaseAngle;
};

// What the visitor does to one geometry (osgUtil::SmoothingVisitor::smooth).
void smooth(Geometry& geometry, double creaseAngle = std::numbers::pi);

}  // namespace sg
