#pragma once

#include <glm/glm.hpp>
#include <limits>

namespace sg {

// Axis-aligned box; starts invalid (min > max) so that expanding by the first point sets it.
struct BoundingBox {
  glm::dvec3 min{std::numeric_limits<double>::max()};
  glm::dvec3 max{-std::numeric_limits<double>::max()};

  bool valid() const { return min.x <= max.x && min.y <= max.y && min.z <= max.z; }
  void expandBy(const glm::dvec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void expandBy(const BoundingBox& other) {
    if (!other.valid()) return;
    expandBy(other.min);
    expandBy(other.max);
  }
  glm::dvec3 center() const { return (min + max) * 0.5; }
  glm::dvec3 size() const { return valid() ? max - min : glm::dvec3(0.0); }
  double radius() const { return valid() ? glm::length(max - min) * 0.5 : 0.0; }
};

}  // namespace sg
