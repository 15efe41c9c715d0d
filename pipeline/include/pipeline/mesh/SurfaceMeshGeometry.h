#pragma once

#include "pipeline/mesh/SurfaceMesh.h"
#include "sg/core/ref_ptr.h"
#include "sg/nodes/Geometry.h"

namespace hes::pipeline {

// The mesh as an indexed triangle sg::Geometry (points to float, per-vertex normals), so the
// scene graph's writers (STL, PLY, OBJ through sg::Registry) can save a stage's surface.
sg::ref_ptr<sg::Geometry> toGeometry(const SurfaceMesh& mesh);

}  // namespace hes::pipeline
