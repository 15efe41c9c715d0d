#include "StlSolids.h"

#include <cmath>

#include "sg/nodes/Geometry.h"
#include "sg/visitors/GeometryInstances.h"

namespace hes::stl {

namespace {
bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
std::string describe(const sg::Geometry& g) {
  return g.name.empty() ? std::string("a geometry") : "geometry '" + g.name + "'";
}
}  // namespace

namespace {

void addSolid(StlSolids& out, const sg::Geometry& geometry, const glm::dmat4& matrix) {
  std::optional<std::string>& problem = out.problem;
  StlSolids::Solid solid;
  solid.name = geometry.name;
  const bool identity = matrix == glm::dmat4(1.0);
  const std::size_t n = geometry.vertices.size();
  auto place = [&](std::uint32_t i) {
    const glm::vec3& v = geometry.vertices[i];
    return identity ? v : glm::vec3(matrix * glm::dvec4(glm::dvec3(v), 1.0));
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
  out.triangleCount += solid.triangles.size();
  out.solids.push_back(std::move(solid));
}

}  // namespace

StlSolids collectSolids(const sg::Node& node) {
  StlSolids out;
  for (const sg::GeometryInstance& instance : sg::collectGeometryInstances(node)) {
    addSolid(out, *instance.geometry, instance.matrix);
    if (out.problem) break;
  }
  return out;
}

}  // namespace hes::stl
