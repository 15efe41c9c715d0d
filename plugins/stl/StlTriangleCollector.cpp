#include "StlTriangleCollector.h"

#include <cmath>

#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Transform.h"

namespace hes::stl {

namespace {
bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
std::string describe(const sg::Geometry& g) {
  return g.name.empty() ? std::string("a geometry") : "geometry '" + g.name + "'";
}
}  // namespace

void StlTriangleCollector::apply(const sg::Group& group) {
  traverse(group);
}

void StlTriangleCollector::apply(const sg::Transform& transform) {
  const glm::dmat4 saved = matrix_;
  matrix_ = matrix_ * transform.matrix;
  traverse(transform);
  matrix_ = saved;
}

void StlTriangleCollector::apply(const sg::Geometry& geometry) {
  if (problem) return;
  Solid solid;
  solid.name = geometry.name;
  const bool identity = matrix_ == glm::dmat4(1.0);
  const std::size_t n = geometry.vertices.size();
  auto place = [&](std::uint32_t i) {
    const glm::vec3& v = geometry.vertices[i];
    return identity ? v : glm::vec3(matrix_ * glm::dvec4(glm::dvec3(v), 1.0));
  };
  for (const sg::PrimitiveSet& set : geometry.primitives) {
    sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      if (problem) return;
      if (a >= n || b >= n || c >= n) {
        problem =
            describe(geometry) + " has a vertex index past its " + std::to_string(n) + " vertices";
        return;
      }
      std::array<glm::vec3, 3> t{place(a), place(b), place(c)};
      if (!finite(t[0]) || !finite(t[1]) || !finite(t[2])) {
        problem = describe(geometry) + " has a vertex that is not a finite number";
        return;
      }
      solid.triangles.push_back(t);
    });
  }
  if (problem) return;
  triangleCount += solid.triangles.size();
  solids.push_back(std::move(solid));
}

}  // namespace hes::stl
