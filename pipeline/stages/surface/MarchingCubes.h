#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <vector>

#include "pipeline/volume/VolumeGeometry.h"

namespace hes::pipeline {

// An indexed triangle list: one point per crossed grid edge, shared by every cube around it.
struct IndexedTriangles {
  std::vector<glm::dvec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// Marching cubes over a box of a scalar field, with one voxel of outside (0) around the box so
// that the surface closes there. Inside is value > iso. Ambiguous faces join their inside corners
// when the face-centre average is above the iso value, which both cubes sharing the face decide
// alike: the result is a closed, consistently oriented 2-manifold with outward normals.
class MarchingCubes {
 public:
  // Fills the samples of box slice k (0 <= k < box size z): row j of the slice starts at
  // `samples + j * rowStride` and holds box size x values.
  using SliceSource = std::function<void(int k, float* samples, std::ptrdiff_t rowStride)>;

  // Points come out in patient millimetres through `geometry` (the grid the box indexes).
  MarchingCubes(const VolumeGeometry& geometry, double isoValue);

  // The box is [lo, lo + size) in the geometry's voxel indices; it may extend past the grid.
  IndexedTriangles extract(const glm::ivec3& lo, const glm::ivec3& size,
                           const SliceSource& source) const;

 private:
  VolumeGeometry geometry_;
  double iso_;
};

}  // namespace hes::pipeline
