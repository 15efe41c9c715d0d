#pragma once

#include <filesystem>
#include <functional>
#include <glm/glm.hpp>

#include "pipeline/mesh/SurfaceMesh.h"
#include "sg/core/ref_ptr.h"

namespace hes_test {

// Marching cubes of a voxelised shape on a grid of `spacing` mm, smoothed by one voxel (the
// surface tests' accurate setup); null when extraction fails.
sg::ref_ptr<hes::pipeline::SurfaceMesh> marchingCubesShape(
    glm::ivec3 dims, double spacing, const std::function<bool(const glm::dvec3& mm)>& inside);

// Marching cubes of the mask in a MetaImage (unsmoothed when sigma is 0); null when the file is
// missing or unreadable.
sg::ref_ptr<hes::pipeline::SurfaceMesh> marchingCubesOfMask(const std::filesystem::path& file,
                                                            double sigmaMm);

// Output triangles whose unit normal has a dot product below minCosine with that of the input
// triangle nearest to their centroid: folded over, which the decimator must never do.
std::size_t flippedAgainstNearestInput(const hes::pipeline::TriMesh& input,
                                       const hes::pipeline::TriMesh& output,
                                       double minCosine = 0.0);
// Output triangles whose normal points against the input's area-weighted mean normal within
// radiusMm of their centroid: for a terraced input, where the nearest triangle may be a step.
std::size_t flippedAgainstInputNearby(const hes::pipeline::TriMesh& input,
                                      const hes::pipeline::TriMesh& output, double radiusMm);

// The mean distance from the points to the surface (exact point-triangle distances, by brute
// force: for small meshes).
double meanDistanceToSurface(const hes::pipeline::TriMesh& points,
                             const hes::pipeline::TriMesh& surface);

}  // namespace hes_test
