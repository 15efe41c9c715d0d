#pragma once

#include "VertexNeighbours.h"
#include "pipeline/mesh/SurfaceMesh.h"

namespace hes::pipeline::smooth {

enum class LaplacianWeights { Uniform, Cotangent };

// One simultaneous (Jacobi) step of the paper's equation (1), read from `in`, written to `out`:
//   out_i = in_i + factor * sum_j w_ij (in_j - in_i) / sum_j w_ij
// Uniform: w_ij = 1. Cotangent: w_ij = cot(alpha_ij) + cot(beta_ij), the angles opposite the
// edge, each cotangent bounded (|cot| <= 1000, an angle of 0.06 degrees) and the sum clamped to
// be non-negative, so that with factor in (0, 1] a vertex moves to a convex combination of its
// ring; a vertex whose weights all vanish falls back to uniform weights. Fixed vertices and
// vertices without neighbours are copied. Runs on two threads for large meshes.
void laplacianStep(const VertexNeighbours& ring, const EdgeQuads& edges, LaplacianWeights weights,
                   double factor, const TriMesh::Point* in, TriMesh::Point* out);

}  // namespace hes::pipeline::smooth
