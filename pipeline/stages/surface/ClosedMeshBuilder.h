#pragma once

#include <optional>
#include <string>

#include "MarchingCubes.h"
#include "pipeline/mesh/SurfaceMesh.h"
#include "sg/core/ref_ptr.h"

namespace hes::pipeline {

// Turns an indexed triangle list that is a closed, consistently oriented 2-manifold into an
// OpenMesh mesh by writing the half-edge connectivity directly: the same mesh that add_face
// would build, without its per-face searches (several times faster on a liver's 400,000
// triangles). It checks what add_face would: every directed edge once with its reverse once, and
// one fan of triangles round every vertex; anything else is refused with a message. A soup from
// MarchingCubes carries its own pairing, which is used as it is (see IndexedTriangles).
class ClosedMeshBuilder {
 public:
  static sg::ref_ptr<SurfaceMesh> build(const IndexedTriangles& soup, std::string& failure);
  // Marching cubes' slabs, written straight into one mesh, a thread per slab (see
  // SlabbedTriangles): the same mesh as
  // from building their merge.
  static sg::ref_ptr<SurfaceMesh> build(const SlabbedTriangles& slabs, std::string& failure);
};

}  // namespace hes::pipeline
