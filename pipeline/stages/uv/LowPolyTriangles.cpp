#include "LowPolyTriangles.h"

#include <algorithm>
#include <cmath>

#include "pipeline/texture/TextureTile.h"

namespace hes::pipeline {
namespace {

double segmentDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  glm::dvec3 ab = b - a;
  double len2 = glm::dot(ab, ab);
  double s = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + s * ab));
}

}  // namespace

LowPolyTriangles::LowPolyTriangles(const TriMesh& lpm) {
  points.reserve(lpm.n_vertices());
  for (auto v : lpm.vertices()) {
    const auto& p = lpm.point(v);
    points.emplace_back(p[0], p[1], p[2]);
    finite = finite && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
  }
  triangles.reserve(lpm.n_faces());
  vertexStart.assign(points.size() + 1, 0);
  double edgeSum = 0.0;
  for (auto f : lpm.faces()) {
    glm::uvec3 t(0u);
    int k = 0;
    for (auto v : lpm.fv_range(f)) {
      if (k < 3) t[k] = std::uint32_t(v.idx());
      ++k;
    }
    triangles.push_back(t);
    glm::dvec3 n = glm::cross(points[t.y] - points[t.x], points[t.z] - points[t.x]);
    double len = glm::length(n);
    usable.push_back(len > 0.0 && std::isfinite(len));
    normals.push_back(len > 0.0 ? n / len : glm::dvec3(0.0));
    edgeSum += glm::length(points[t.y] - points[t.x]) + glm::length(points[t.z] - points[t.y]) +
               glm::length(points[t.x] - points[t.z]);
    for (int c = 0; c < 3; ++c)
      ++vertexStart[t[c] + 1];
  }
  meanEdge = triangles.empty() ? 0.0 : edgeSum / (3.0 * double(triangles.size()));
  for (std::size_t v = 0; v < points.size(); ++v)
    vertexStart[v + 1] += vertexStart[v];
  vertexTriangles.resize(vertexStart.back());
  std::vector<std::uint32_t> fill(vertexStart.begin(), vertexStart.end() - 1);
  for (std::uint32_t i = 0; i < triangles.size(); ++i)
    for (int c = 0; c < 3; ++c)
      vertexTriangles[fill[triangles[i][c]]++] = i;
}

glm::dvec2 LowPolyTriangles::uvOf(const RayHit& hit) {
  const auto& c = TextureTile::kCornersUv;
  return (1.0 - hit.alpha - hit.beta) * c[0] + hit.alpha * c[1] + hit.beta * c[2];
}

double LowPolyTriangles::distance(std::uint32_t t, const glm::dvec3& p) const {
  RayHit hit = cast(t, p, 0.0);
  if (hit.ok && hit.inside() >= 0.0) return std::abs(height(t, p));
  const glm::uvec3& c = triangles[t];
  return std::min({segmentDistance(p, points[c.x], points[c.y]),
                   segmentDistance(p, points[c.y], points[c.z]),
                   segmentDistance(p, points[c.z], points[c.x])});
}

}  // namespace hes::pipeline
