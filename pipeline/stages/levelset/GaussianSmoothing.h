#pragma once

#include "pipeline/volume/LargePageAllocator.h"

#include <glm/glm.hpp>
#include <vector>

namespace hes::pipeline::levelset {

// Separable Gaussian blur with sigma in mm; an axis whose spacing is above 3 sigma is skipped
// (the kernel would be a single tap). Borders are clamped.
VoxelBuffer<float> gaussianSmooth(const VoxelBuffer<float>& voxels, glm::ivec3 dims,
                                  glm::dvec3 spacing, double sigmaMm, int threads);

}  // namespace hes::pipeline::levelset
