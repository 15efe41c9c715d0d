#pragma once

// ITK 5.2's QuadEdgeMesh filters that the paper used, on a HES mesh, for the smoothing and
// decimation peer benchmark: SmoothingQuadEdgeMeshFilter (with DelaunayConformingQuadEdgeMesh
// Filter after every round) and SquaredEdgeLengthDecimationQuadEdgeMeshFilter.
#include <cstddef>
#include <string>

#include "pipeline/mesh/SurfaceMesh.h"

namespace hes_peers {

struct ItkMeshResult {
  double ms = 0.0;        // the filter's Update() only, not the conversion
  std::size_t faces = 0;  // of the output
  double volumeMl = 0.0;  // enclosed by the output
  std::string error;      // empty when it ran
};

// Uniform weights (itk::OnesMatrixCoefficients), as the paper's equation (1) with w = 1.
ItkMeshResult runItkSmoothing(const hes::pipeline::TriMesh& mesh, unsigned rounds,
                              double relaxation, bool delaunay);
ItkMeshResult runItkSquaredEdgeDecimation(const hes::pipeline::TriMesh& mesh, std::size_t faces);

}  // namespace hes_peers
