#include "sg/visitors/SmoothingVisitor.h"

#include <glm/glm.hpp>
#include <map>
#include <tuple>

#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"

namespace sg {

void SmoothingVisitor::apply(Group& group) {
  traverse(group);
}
void SmoothingVisitor::apply(Geometry& geometry) {
  smooth(geometry, creaseAngle);
}

namespace {

struct PositionLess {
  bool operator()(const glm::vec3& a, const glm::vec3& b) const {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  }
};

// Crease angle pi: osgUtil's smooth_old. Face normals (cross products, so area weighted) are
// summed into every vertex sharing the exact position, then normalised.
void smoothWelded(Geometry& geometry) {
  std::map<glm::vec3, glm::vec3, PositionLess> sums;
  for (const auto& set : geometry.primitives)
    forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      const glm::vec3& p0 = geometry.vertices[a];
      const glm::vec3& p1 = geometry.vertices[b];
      const glm::vec3& p2 = geometry.vertices[c];
      const glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
      sums[p0] += n;
      sums[p1] += n;
      sums[p2] += n;
    });
  geometry.normals.assign(geometry.vertices.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i < geometry.vertices.size(); ++i) {
    auto it = sums.find(geometry.vertices[i]);
    if (it == sums.end()) continue;
    const float length = glm::length(it->second);
    geometry.normals[i] = length > 0.0f ? it->second / length : it->second;
  }
  geometry.normalBinding = Binding::PerVertex;
}

}  // namespace

void smooth(Geometry& geometry, double creaseAngle) {
  if (geometry.vertices.empty()) return;
  (void)creaseAngle;
  smoothWelded(geometry);
  geometry.dirty();
}

}  // namespace sg
