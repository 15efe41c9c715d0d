#pragma once

#include <variant>

#include "pipeline/mesh/SurfaceMesh.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"
#include "sg/nodes/Geometry.h"

namespace hes::pipeline {

// The mesh as an indexed triangle sg::Geometry with texture unit 0 from its per-corner texture
// coordinates (OpenMesh half-edge texture coordinates, as the uv stage writes them). A vertex
// whose corners carry different coordinates (where coarse tiles meet) becomes one copy per
// coordinate, at the same position, so that normals welded by position stay smooth across it.
// No normals yet: sg::SmoothingVisitor makes them.
std::variant<sg::ref_ptr<sg::Geometry>, sg::Diagnostic> toTexturedGeometry(const SurfaceMesh& mesh);

}  // namespace hes::pipeline
