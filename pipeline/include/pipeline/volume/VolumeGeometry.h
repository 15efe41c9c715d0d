#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>

namespace hes::pipeline {

// Where a voxel grid sits in DICOM patient coordinates (LPS, millimetres), as ITK's image
// geometry: physical = origin + direction * (spacing * index). Columns of `direction` are the
// patient directions of the i, j and k axes.
struct VolumeGeometry {
  glm::ivec3 dims{0};
  glm::dvec3 spacing{1.0};
  glm::dvec3 origin{0.0};
  glm::dmat3 direction{1.0};

  std::size_t voxelCount() const {
    return std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z);
  }
  // Linear index of voxel (i, j, k): i fastest, as DICOM rows and MetaImage store them.
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * std::size_t(dims.y) + std::size_t(j)) * std::size_t(dims.x) +
           std::size_t(i);
  }
  bool contains(const glm::ivec3& ijk) const {
    return ijk.x >= 0 && ijk.y >= 0 && ijk.z >= 0 && ijk.x < dims.x && ijk.y < dims.y &&
           ijk.z < dims.z;
  }
  glm::dvec3 indexToPhysical(const glm::dvec3& ijk) const {
    return origin + direction * (spacing * ijk);
  }
  glm::dvec3 physicalToIndex(const glm::dvec3& p) const {
    return (glm::inverse(direction) * (p - origin)) / spacing;
  }
  // Same grid: dims equal, spacing, origin and direction within `tolerance` (mm, or unitless).
  bool sameGrid(const VolumeGeometry& other, double tolerance = 1e-3) const;
};

}  // namespace hes::pipeline
