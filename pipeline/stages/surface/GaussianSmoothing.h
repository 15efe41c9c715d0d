#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "pipeline/volume/Volume.h"
#include "sg/core/ref_ptr.h"

namespace hes::pipeline {

// Gaussian blur of a mask (non-zero = 1, else 0) into a float field: separable, the same sigma in
// millimetres along every axis (so in voxels it follows each axis's spacing), each kernel
// truncated at 3 sigma and normalised to sum 1. Outside the mask's grid the mask reads 0.
//
// It streams: slices of a box come out one after another, and only the 2 r + 1 slices already
// blurred along x and y that the z kernel needs are held (a few megabytes for a CT liver's box,
// where the whole blurred box would be forty).
class GaussianSmoothing {
 public:
  // Blurs `mask` over the voxel box [lo, lo + size) of its grid; the box may reach past the grid.
  GaussianSmoothing(const LabelVolume& mask, double sigmaMm, const glm::ivec3& lo,
                    const glm::ivec3& size);

  // Writes box slice k: row j at out + j * rowStride, size.x values. Slices must be asked for in
  // increasing k.
  void slice(int k, float* out, std::ptrdiff_t rowStride);

  // The whole box as a volume, whose geometry is the box's own grid.
  static sg::ref_ptr<ImageVolume> apply(const LabelVolume& mask, double sigmaMm,
                                        const glm::ivec3& lo, const glm::ivec3& size);
  static sg::ref_ptr<ImageVolume> apply(const LabelVolume& mask, double sigmaMm);

  // Kernel half-widths in voxels on this grid.
  static glm::ivec3 radius(const VolumeGeometry& grid, double sigmaMm);
  // Normalised weights for offsets -r..r, r = ceil(3 sigma); just {1} for a negligible sigma.
  static std::vector<float> kernel(double sigmaVoxels);

 private:
  // Blurs the mask's slice z (a grid index) along x and y into ring slot z; false if all 0.
  bool blurSlice(int z);

  const LabelVolume& mask_;
  glm::ivec3 lo_, size_;
  std::vector<float> wx_, wy_, wz_;
  glm::ivec3 r_;
  std::size_t sliceSize_;
  std::vector<float> line_;  // one mask row with x padding
  std::vector<float> rows_;  // the rows the y kernel reads, blurred along x
  std::vector<std::uint8_t> rowUsed_;
  std::vector<float> ring_;  // 2 r_z + 1 slices blurred along x and y
  std::vector<std::uint8_t> slotUsed_;
  int nextSlice_;  // the next grid slice to blur into the ring
};

}  // namespace hes::pipeline
