#pragma once

#include <filesystem>
#include <optional>
#include <utility>

#include "pipeline/mesh/SurfaceMesh.h"

namespace hes_test {

// The CHAOS liver as the paper's two meshes: marching cubes of the mask (smoothed by one voxel),
// decimated by OpenMesh's quadric Decimater (there is no decimate stage to call here) to about
// `fine` and `coarse` triangles. nullopt when the mask cannot be read.
std::optional<std::pair<hes::pipeline::TriMesh, hes::pipeline::TriMesh>> liverMeshes(
    const std::filesystem::path& mask, std::size_t fine = 12000, std::size_t coarse = 750);

}  // namespace hes_test
