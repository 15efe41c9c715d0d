#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "sg/math/BoundingBox.h"
#include "sg/nodes/Node.h"
#include "sg/nodes/PrimitiveSet.h"

namespace sg {

// How an attribute array maps onto vertices (osg::Array::Binding without the deprecated ones).
enum class Binding : std::uint8_t { Off, Overall, PerPrimitiveSet, PerVertex };

// A drawable leaf. Arrays are plain members; whoever changes them calls dirty(), which drops the
// cached bound and bumps the revision the renderer compares to decide on a re-upload.
class Geometry : public Inherit<Node, Geometry> {
 public:
  std::vector<glm::vec3> vertices;
  std::vector<glm::vec3> normals;
  Binding normalBinding = Binding::PerVertex;
  std::vector<glm::vec4> colors;
  Binding colorBinding = Binding::PerVertex;
  std::vector<glm::vec4> tangents;
  std::vector<std::vector<glm::vec2>> texCoords;  // one array per texture unit
  std::vector<PrimitiveSet> primitives;

  void dirty() {
    ++revision_;
    boundValid_ = false;
  }
  std::uint64_t revision() const { return revision_; }

  // Bound of the vertices in local coordinates, computed on first use after dirty().
  const BoundingBox& bound() const;

  std::uint64_t triangleCount() const;

  // Empty when the arrays are consistent; otherwise what is wrong (an index past the vertex
  // array, an attribute array of the wrong length).
  std::string validate() const;

 private:
  std::uint64_t revision_ = 0;
  mutable BoundingBox bound_;
  mutable bool boundValid_ = false;
};

}  // namespace sg
