#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace hes::pipeline {

// A uniform grid over triangle bounds: each cell lists the triangles whose bounding boxes meet
// it (flat arrays), so the triangles within a distance of a point are found without a scan.
class TriangleGrid {
 public:
  // `cellSize` > 0; about the mean edge length keeps a few triangles per cell.
  TriangleGrid(const std::vector<glm::dvec3>& points, const std::vector<glm::uvec3>& triangles,
               double cellSize);

  // Calls visit(triangle) once for every triangle whose bounds meet the cube of half-side
  // `radius` around `p` (a superset of the triangles within `radius` of p).
  template <class Visit>
  void forEachNear(const glm::dvec3& p, double radius, Visit&& visit) {
    glm::ivec3 lo = cellOf(p - glm::dvec3(radius)), hi = cellOf(p + glm::dvec3(radius));
    ++stamp_;
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) {
          std::size_t cell = (std::size_t(z) * dims_.y + std::size_t(y)) * dims_.x + std::size_t(x);
          for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
            std::uint32_t t = cellTriangles_[k];
            if (seen_[t] == stamp_) continue;
            seen_[t] = stamp_;
            visit(t);
          }
        }
  }

  // A radius around p whose query meets every triangle.
  double reachFrom(const glm::dvec3& p) const { return glm::length(p - centre_) + reach_; }

 private:
  glm::ivec3 cellOf(const glm::dvec3& p) const;

  glm::dvec3 origin_{0.0};
  double inverseCell_ = 1.0;
  double reach_ = 0.0;
  glm::dvec3 centre_{0.0};
  glm::ivec3 dims_{1};
  std::vector<std::uint32_t> cellStart_, cellTriangles_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
};

}  // namespace hes::pipeline
