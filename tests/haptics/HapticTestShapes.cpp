#include "HapticTestShapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "sg/nodes/HapticNode.h"
#include "sg/nodes/PrimitiveSet.h"

namespace hes_test {

sg::ref_ptr<sg::Geometry> icosphere(double radius, int subdivisions, const glm::dvec3& centre) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<glm::dvec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                               {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                               {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::uint32_t, 3>> f = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& p : v)
    p = glm::normalize(p);
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto middle = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(glm::normalize(v[a] + v[b]));
      mid[key] = std::uint32_t(v.size() - 1);
      return std::uint32_t(v.size() - 1);
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    for (const auto& tri : f) {
      const std::uint32_t a = middle(tri[0], tri[1]), b = middle(tri[1], tri[2]),
                          c = middle(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  auto geometry = sg::Geometry::create();
  for (const auto& p : v)
    geometry->vertices.push_back(glm::vec3(centre + p * radius));
  std::vector<std::uint32_t> indices;
  for (const auto& tri : f)
    indices.insert(indices.end(), tri.begin(), tri.end());
  geometry->primitives.push_back(
      sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, std::move(indices)));
  geometry->dirty();
  return geometry;
}

sg::ref_ptr<sg::Geometry> floorSquare(double half) {
  auto geometry = sg::Geometry::create();
  const float h = float(half);
  geometry->vertices = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  geometry->primitives.push_back(
      sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 1, 2, 0, 2, 3}));
  geometry->dirty();
  return geometry;
}

sg::haptics::HapticScene hapticScene(const sg::ref_ptr<sg::Geometry>& geometry,
                                     const sg::TissueMaterial& material) {
  auto node = sg::HapticNode::create();
  node->material = material;
  node->addChild(geometry);
  return sg::haptics::HapticScene::fromNode(*node);
}

}  // namespace hes_test
