#include "TriangleGrid.h"

#include <algorithm>
#include <cmath>

namespace hes::pipeline {

TriangleGrid::TriangleGrid(const std::vector<glm::dvec3>& points,
                           const std::vector<glm::uvec3>& triangles, double cellSize) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const auto& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  if (points.empty()) lo = hi = glm::dvec3(0.0);
  glm::dvec3 extent = hi - lo;
  // Cap the cell count (a huge box from one stray point must not allocate without bound).
  double cell = std::max(cellSize, 1e-9);
  double longest = std::max({extent.x, extent.y, extent.z});
  cell = std::max(cell, longest / 256.0);
  inverseCell_ = 1.0 / cell;
  origin_ = lo;
  reach_ = 0.5 * glm::length(extent) + cell;
  centre_ = 0.5 * (lo + hi);
  dims_ = glm::ivec3(glm::floor(extent * inverseCell_)) + 1;

  std::size_t cells = std::size_t(dims_.x) * dims_.y * dims_.z;
  cellStart_.assign(cells + 1, 0);
  auto forCells = [&](const glm::uvec3& t, auto&& f) {
    glm::dvec3 a = points[t.x], b = points[t.y], c = points[t.z];
    glm::ivec3 l = cellOf(glm::min(a, glm::min(b, c))), h = cellOf(glm::max(a, glm::max(b, c)));
    for (int z = l.z; z <= h.z; ++z)
      for (int y = l.y; y <= h.y; ++y)
        for (int x = l.x; x <= h.x; ++x)
          f((std::size_t(z) * dims_.y + std::size_t(y)) * dims_.x + std::size_t(x));
  };
  for (const auto& t : triangles)
    forCells(t, [&](std::size_t c) { ++cellStart_[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c)
    cellStart_[c + 1] += cellStart_[c];
  cellTriangles_.resize(cellStart_[cells]);
  std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::uint32_t i = 0; i < triangles.size(); ++i)
    forCells(triangles[i], [&](std::size_t c) { cellTriangles_[fill[c]++] = i; });
  seen_.assign(triangles.size(), 0);
}

glm::ivec3 TriangleGrid::cellOf(const glm::dvec3& p) const {
  glm::dvec3 q = (p - origin_) * inverseCell_;
  glm::ivec3 c;
  for (int k = 0; k < 3; ++k) {
    double v = std::floor(q[k]);
    c[k] = !(v > 0.0) ? 0 : (v >= double(dims_[k]) ? dims_[k] - 1 : int(v));
  }
  return c;
}

}  // namespace hes::pipeline
