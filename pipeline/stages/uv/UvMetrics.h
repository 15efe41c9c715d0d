#pragma once

#include <cstddef>
#include <glm/glm.hpp>

#include "pipeline/mesh/SurfaceMesh.h"

namespace hes::pipeline {

struct UvMetricsOptions {
  // A triangle whose area in tile space is below this fraction of a tile's shows (nearly) one
  // texel of a 1024-wide texture: a solid colour. A fine triangle of a 16x finer mesh covers
  // about 1/16 of a tile.
  double degenerateAreaFraction = 1e-5;
  // Largest mismatch, in tile edges, between the texture seen from an edge's two faces that
  // still counts as continuous (1e-3: one texel of a 1024-wide tile).
  double seamTolerance = 1e-3;
};

struct UvMetrics {
  std::size_t triangles = 0;
  std::size_t missing = 0;     // triangles with a non-finite texture coordinate
  std::size_t degenerate = 0;  // UV area below the threshold (missing ones included)
  // Texture stretch: larger over smaller singular value of the map from a triangle's plane to
  // tile space (square texels there), over the non-degenerate triangles.
  double stretchMedian = 0.0, stretchP95 = 0.0, stretchMax = 0.0;
  std::size_t splitEdges = 0;           // interior edges whose two faces carry different UVs
  std::size_t seamDiscontinuities = 0;  // ... where the texture does not continue across
  double seamMismatchMax = 0.0;         // largest such mismatch, tile edges
};

// Measures the halfedge texture coordinates of a closed mesh (TextureTile's tiling). The mesh
// must have halfedge texture coordinates; otherwise every triangle counts as missing.
UvMetrics measureUv(const TriMesh& mesh, const UvMetricsOptions& options = {});

// Larger over smaller singular value of the linear map taking the triangle p0 p1 p2 onto t0 t1 t2
// (2D, square units); infinity for a degenerate image, 0 for a degenerate 3D triangle.
double triangleStretch(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                       const glm::dvec2& t0, const glm::dvec2& t1, const glm::dvec2& t2);

}  // namespace hes::pipeline
