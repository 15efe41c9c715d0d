#pragma once

#include <glm/glm.hpp>

#include "pipeline/mesh/SurfaceMesh.h"
#include "sg/core/ref_ptr.h"

namespace hes_test {

// A closed marching-cubes sphere of `radiusMm` on a 1 mm grid, centred off the voxel lattice;
// `sigmaMm` > 0 blurs the mask first (vertices anywhere along the cube edges: slivers).
sg::ref_ptr<hes::pipeline::SurfaceMesh> marchingCubesSphere(double radiusMm, double sigmaMm);

// Moves every vertex along the ray from `centre` by a uniform random amount in [-a, a] mm.
void jitterRadially(hes::pipeline::TriMesh& mesh, const glm::dvec3& centre, double amplitudeMm,
                    unsigned seed);

struct RadiusStats {
  double mean = 0.0, stddev = 0.0;
};
// Distances of the vertices from their centroid.
RadiusStats radiusStats(const hes::pipeline::TriMesh& mesh);

// A mesh from points and triangles (counter-clockwise seen from outside).
hes::pipeline::TriMesh makeMesh(const std::vector<glm::dvec3>& points,
                                const std::vector<glm::ivec3>& triangles);

bool allPointsFinite(const hes::pipeline::TriMesh& mesh);

}  // namespace hes_test
