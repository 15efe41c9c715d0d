#pragma once

#include "pipeline/volume/LargePageAllocator.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace hes::pipeline::levelset {

// Exact squared Euclidean distance (mm^2) from every voxel to the nearest voxel where
// mask == value (Felzenszwalb and Huttenlocher's separable transform, with anisotropic
// spacing). Voxels with mask == value get 0; with no such voxel everything is +infinity.
VoxelBuffer<float> squaredDistanceTo(const VoxelBuffer<std::uint8_t>& mask, glm::ivec3 dims,
                                     glm::dvec3 spacing, std::uint8_t value, int threads);

}  // namespace hes::pipeline::levelset
