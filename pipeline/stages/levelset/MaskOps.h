#pragma once

#include "pipeline/volume/LargePageAllocator.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace hes::pipeline::levelset {

// Keeps the 6-connected components of (mask != 0) that hold one of the seeds; clears the rest.
// Returns the number of voxels kept.
std::size_t keepComponentsWithSeeds(VoxelBuffer<std::uint8_t>& mask, glm::ivec3 dims,
                                    const std::vector<glm::ivec3>& seeds);

// Sets every background voxel not 6-connected to the volume's border.
void fillHoles3d(VoxelBuffer<std::uint8_t>& mask, glm::ivec3 dims);

// Sets the background components (6-connected) of at most maxVoxels that do not reach the border.
void fillSmallHoles(VoxelBuffer<std::uint8_t>& mask, glm::ivec3 dims, std::size_t maxVoxels);
// Same as fillHoles3d in each slice k (4-connected to the slice border): vessels that reach the
// liver's surface through other slices are no 3D holes but are holes in most axial slices.
void fillHolesPerSlice(VoxelBuffer<std::uint8_t>& mask, glm::ivec3 dims);

// Watershed of the depth map with a neck criterion: the voxels of `core` are flooded from the
// deepest down (depth: sqrt(squaredDepth), the distance to the outside); where two flooded parts
// meet at a depth below `ratio` times the deepest point of the shallower part, the meeting voxel
// leaves the core, so the parts stay apart. Two blobs touching across a thin neck come apart;
// a tapering lobe (no deeper point of its own) or a broad join never does. Returns the number of
// voxels removed. ratio in (0, 1).
std::size_t splitAtNecks(VoxelBuffer<std::uint8_t>& core, const VoxelBuffer<float>& squaredDepth,
                         glm::ivec3 dims, double ratio);

}  // namespace hes::pipeline::levelset
