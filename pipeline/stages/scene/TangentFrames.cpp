#include "TangentFrames.h"

#include <cmath>

namespace hes::pipeline {

void computeTangents(sg::Geometry& geometry) {
  const std::size_t n = geometry.vertices.size();
  std::vector<glm::dvec3> sumU(n, glm::dvec3(0.0)), sumV(n, glm::dvec3(0.0));
  const auto& uv = geometry.texCoords.at(0);
  for (const auto& set : geometry.primitives) {
    sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      if (a >= n || b >= n || c >= n) return;
      const glm::dvec3 e1 = glm::dvec3(geometry.vertices[b] - geometry.vertices[a]);
      const glm::dvec3 e2 = glm::dvec3(geometry.vertices[c] - geometry.vertices[a]);
      const glm::dvec2 d1 = glm::dvec2(uv[b] - uv[a]), d2 = glm::dvec2(uv[c] - uv[a]);
      const double det = d1.x * d2.y - d2.x * d1.y;
      if (!(std::abs(det) > 1e-20)) return;
      // Not normalised per triangle: larger triangles weigh more, as their area would.
      const glm::dvec3 du = (e1 * d2.y - e2 * d1.y) / det;
      const glm::dvec3 dv = (e2 * d1.x - e1 * d2.x) / det;
      const double area = 0.5 * glm::length(glm::cross(e1, e2));
      const double w = area / std::max(glm::length(du), 1e-30);
      for (const std::uint32_t v : {a, b, c}) {
        sumU[v] += du * w;
        sumV[v] += dv * w;
      }
    });
  }
  geometry.tangents.assign(n, glm::vec4(1, 0, 0, 1));
  for (std::size_t v = 0; v < n; ++v) {
    const glm::dvec3 normal =
        v < geometry.normals.size() ? glm::dvec3(geometry.normals[v]) : glm::dvec3(0, 0, 1);
    glm::dvec3 t = sumU[v] - normal * glm::dot(normal, sumU[v]);
    if (!(glm::length(t) > 1e-12)) {
      // Any direction in the tangent plane: the one least aligned with the normal's axes.
      const glm::dvec3 axis = std::abs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
      t = glm::cross(normal, glm::cross(axis, normal));
    }
    t = glm::normalize(t);
    const double handedness = glm::dot(glm::cross(normal, t), sumV[v]) < 0.0 ? -1.0 : 1.0;
    geometry.tangents[v] = glm::vec4(glm::vec3(t), float(handedness));
  }
  geometry.dirty();
}

}  // namespace hes::pipeline
