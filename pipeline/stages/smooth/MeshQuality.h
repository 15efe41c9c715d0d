#pragma once

#include "pipeline/mesh/SurfaceMesh.h"

namespace hes::pipeline {

// The figures a smoothing run is judged by: how much volume it cost and how well shaped the
// triangles are (the smallest angle of a triangle: 60 degrees is equilateral, 0 a sliver).
struct MeshQuality {
  double volumeMm3 = 0.0;        // signed; positive when the faces point outward
  double minAngleDeg = 0.0;      // the smallest angle of any triangle
  double meanMinAngleDeg = 0.0;  // each triangle's smallest angle, averaged over triangles
};

// Volume by the divergence theorem about the first vertex (so a far-off patient origin costs
// no precision); meaningful for a closed mesh. Needs a mesh without deleted faces (every face
// index is read). An empty mesh gives zeros.
MeshQuality measureQuality(const TriMesh& mesh);

}  // namespace hes::pipeline
