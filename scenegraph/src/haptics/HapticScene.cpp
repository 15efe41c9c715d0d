#include "sg/haptics/HapticScene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sg/nodes/Geometry.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/PrimitiveSet.h"
#include "sg/visitors/AccumulatingVisitor.h"

namespace sg::haptics {

namespace {

class HapticGeometryCollector : public AccumulatingVisitor {
 public:
  HapticGeometryCollector() : AccumulatingVisitor(TraversalMode::ActiveChildren) {}
  using AccumulatingVisitor::apply;

  void apply(const HapticNode& node) override {
    const int saved = current_;
    current_ = int(materials.size());
    materials.push_back(node.material);
    AccumulatingVisitor::apply(static_cast<const Group&>(node));
    current_ = saved;
  }

  void apply(const Geometry& geometry) override {
    if (current_ < 0) return;
    const glm::dmat4& m = matrix();
    const auto& v = geometry.vertices;
    for (const auto& set : geometry.primitives) {
      forEachTriangle(set, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
        if (i >= v.size() || j >= v.size() || k >= v.size()) return;
        HapticTriangle t;
        t.a = glm::dvec3(m * glm::dvec4(glm::dvec3(v[i]), 1.0));
        t.b = glm::dvec3(m * glm::dvec4(glm::dvec3(v[j]), 1.0));
        t.c = glm::dvec3(m * glm::dvec4(glm::dvec3(v[k]), 1.0));
        const glm::dvec3 n = glm::cross(t.b - t.a, t.c - t.a);
        // Degenerate or non-finite triangles cannot be touched and would only confuse the BVH.
        if (!(glm::dot(n, n) > 0.0) || !std::isfinite(glm::dot(n, n))) return;
        t.material = std::uint32_t(current_);
        triangles.push_back(t);
      });
    }
  }

  std::vector<HapticTriangle> triangles;
  std::vector<TissueMaterial> materials;

 private:
  int current_ = -1;
};

std::vector<HapticTriangle> withValidMaterials(std::vector<HapticTriangle> triangles,
                                               std::size_t materialCount) {
  for (auto& t : triangles)
    if (t.material >= materialCount) t.material = 0;
  return triangles;
}

}  // namespace

HapticScene HapticScene::fromNode(const Node& root) {
  HapticGeometryCollector collector;
  root.accept(collector);
  return HapticScene(std::move(collector.triangles), std::move(collector.materials));
}

HapticScene::HapticScene(std::vector<HapticTriangle> triangles,
                         std::vector<TissueMaterial> materials)
    : bvh_(withValidMaterials(std::move(triangles), std::max<std::size_t>(materials.size(), 1))),
      materials_(std::move(materials)) {
  hapticNodes_ = materials_.size();
  if (materials_.empty()) materials_.push_back(TissueMaterial{});
  lo_ = glm::dvec3(std::numeric_limits<double>::infinity());
  hi_ = -lo_;
  for (const auto& t : bvh_.triangles()) {
    lo_ = glm::min(lo_, glm::min(t.a, glm::min(t.b, t.c)));
    hi_ = glm::max(hi_, glm::max(t.a, glm::max(t.b, t.c)));
  }
  if (bvh_.triangles().empty()) lo_ = hi_ = glm::dvec3(0.0);
}

bool HapticScene::contains(const glm::dvec3& p) const {
  static const glm::dvec3 directions[3] = {
      {0.5773, 0.5801, 0.5746}, {-0.3119, 0.8433, -0.4377}, {0.7071, -0.2213, -0.6716}};
  int odd = 0;
  for (const auto& d : directions)
    odd += int(bvh_.countCrossings(p, d) & 1u);
  return odd >= 2;
}

HapticScene HapticScene::withMaterial(const TissueMaterial& material) const {
  std::vector<HapticTriangle> triangles = bvh_.triangles();
  for (auto& t : triangles)
    t.material = 0;
  return HapticScene(std::move(triangles), {material});
}

}  // namespace sg::haptics
