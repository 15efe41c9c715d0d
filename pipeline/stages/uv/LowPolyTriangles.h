#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "RayTriangle.h"
#include "pipeline/mesh/SurfaceMesh.h"

namespace hes::pipeline {

// The coarse mesh (LPM) as flat arrays for the hot loops: triangle corners in the face's
// half-edge order (corner k shows TextureTile::kCornersUv[k]), unit normals, and for each vertex
// the triangles around it.
class LowPolyTriangles {
 public:
  explicit LowPolyTriangles(const TriMesh& lpm);

  std::size_t size() const { return triangles.size(); }
  // Ray from p + offset * n_T along -n_T (the paper's construction) against triangle t.
  RayHit cast(std::uint32_t t, const glm::dvec3& p, double offset) const {
    const glm::uvec3& c = triangles[t];
    return intersectRayTriangle(p + offset * normals[t], -normals[t], points[c.x], points[c.y],
                                points[c.z]);
  }
  // Equations (13)-(14): the texture coordinates of barycentrics (alpha, beta) on a tile.
  static glm::dvec2 uvOf(const RayHit& hit);
  // Signed height of p above triangle t's plane.
  double height(std::uint32_t t, const glm::dvec3& p) const {
    return glm::dot(p - points[triangles[t].x], normals[t]);
  }
  // Euclidean distance from p to triangle t.
  double distance(std::uint32_t t, const glm::dvec3& p) const;

  std::vector<glm::dvec3> points;
  std::vector<glm::uvec3> triangles;
  std::vector<glm::dvec3> normals;
  std::vector<bool> usable;  // false for a degenerate (zero-area) triangle: it has no normal
  std::vector<std::uint32_t> vertexStart, vertexTriangles;  // CSR: triangles around each vertex
  double meanEdge = 0.0;
  bool finite = true;
};

}  // namespace hes::pipeline
