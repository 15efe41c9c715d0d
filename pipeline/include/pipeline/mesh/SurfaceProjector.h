#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/mesh/SurfaceMesh.h"

namespace hes::pipeline {

// Closest points on a fixed triangle surface: a uniform grid over the triangles' bounds (flat
// arrays, cells about twice the mean edge long), searched in growing cubes until the nearest
// triangle found lies within the cube, so the answer is exact. (Filing each triangle under its
// centroid's cell alone builds faster but makes every query look further: slower overall here.)
class SurfaceProjector {
 public:
  struct Hit {
    TriMesh::Point point;   // the closest point on the surface
    TriMesh::Point normal;  // unit normal of the triangle it lies on
    double distance = 0.0;
  };

  // `surface` must have at least one non-degenerate triangle; it is copied into flat arrays.
  explicit SurfaceProjector(const TriMesh& surface);

  Hit closest(const TriMesh::Point& p);
  bool empty() const { return triangles_.empty(); }

 private:
  void cellOf(const TriMesh::Point& p, int cell[3]) const;

  std::vector<TriMesh::Point> points_;
  std::vector<std::uint32_t> triangles_;  // three corners per triangle
  TriMesh::Point origin_{0.0, 0.0, 0.0};
  double cellSize_ = 1.0;
  int dims_[3] = {1, 1, 1};
  std::vector<std::uint32_t> cellStart_, cellTriangles_;
  std::vector<std::uint32_t> seen_;  // by triangle: the query that last tested it
  std::uint32_t stamp_ = 0;
};

}  // namespace hes::pipeline
