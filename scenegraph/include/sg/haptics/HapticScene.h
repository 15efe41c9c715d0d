#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "sg/haptics/TriangleBvh.h"
#include "sg/nodes/TissueMaterial.h"

namespace sg {
class Node;
}

namespace sg::haptics {

// What the servo loop touches: every triangle under every HapticNode of a scene, in the scene
// root's coordinates (the Transforms above it applied), each with its node's material, and a
// BVH over them. Immutable once built, so the servo thread reads it without locks while the
// application builds the next one.
class HapticScene {
 public:
  // Walks `root` (active Switch children only). Geometry outside any HapticNode is not touched;
  // the innermost HapticNode's material applies.
  static HapticScene fromNode(const Node& root);
  HapticScene(std::vector<HapticTriangle> triangles, std::vector<TissueMaterial> materials);

  const TriangleBvh& bvh() const { return bvh_; }
  const std::vector<HapticTriangle>& triangles() const { return bvh_.triangles(); }
  const std::vector<TissueMaterial>& materials() const { return materials_; }
  const TissueMaterial& materialOf(std::uint32_t triangle) const {
    return materials_[bvh_.triangles()[triangle].material];
  }
  std::size_t hapticNodeCount() const { return hapticNodes_; }
  bool empty() const { return bvh_.triangles().empty(); }
  glm::dvec3 boundMin() const { return lo_; }
  glm::dvec3 boundMax() const { return hi_; }

  // Whether p is inside the closed surface: ray parity, voted over three skew directions so
  // that a ray grazing an edge does not decide it.
  bool contains(const glm::dvec3& p) const;

  // A copy whose every material is `material` (the presets and --stiffness-kpa).
  HapticScene withMaterial(const TissueMaterial& material) const;

 private:
  TriangleBvh bvh_;
  std::vector<TissueMaterial> materials_;
  glm::dvec3 lo_{0.0}, hi_{0.0};
  std::size_t hapticNodes_ = 0;
};

}  // namespace sg::haptics
