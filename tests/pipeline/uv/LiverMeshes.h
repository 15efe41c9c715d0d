#pragma once

#include <filesystem>
#include <optional>
#include <utility>

#include "pipeline/mesh/SurfaceMesh.h"

namespace hes_test {

// How the two meshes are decimated from the marching-cubes surface.
enum class LpmPath {
  // OpenMesh's quadric Decimater to about `fine` (the HPM) and from that to about `coarse` (the
  // LPM): long triangles.
  Quadric,
  // As hes-pipeline liver with the paper preset: the decimate stage's edge-length decimation to
  // exactly `fine` and `coarse` triangles (made even), the LPM then relaxed for 8 rounds onto the
  // marching-cubes surface (TriangleRelaxation): nearly equilateral coarse triangles.
  Pipeline,
};

// The CHAOS liver as the paper's two meshes: marching cubes of the mask (smoothed by one voxel),
// decimated as `lpm` says. nullopt when the mask cannot be read.
std::optional<std::pair<hes::pipeline::TriMesh, hes::pipeline::TriMesh>> liverMeshes(
    const std::filesystem::path& mask, std::size_t fine = 12000, std::size_t coarse = 750,
    LpmPath lpm = LpmPath::Quadric);

}  // namespace hes_test
