#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/mesh/SurfaceMesh.h"

namespace hes::pipeline::smooth {

// The quad around every edge as plain vertex indices: p -> q is the edge's first half-edge, a
// the vertex opposite it in that half-edge's triangle (p, q, a), b the one opposite in the other
// triangle (q, p, b); kNone on a border. The smoothing rounds read edges here instead of
// chasing OpenMesh's half-edges, and a flip updates the five edges it touches in place.
struct EdgeQuad {
  std::uint32_t p, q, a, b;
};

class EdgeQuads {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  // Needs a mesh without deleted elements (garbage-collected). Reuses the storage.
  void build(const TriMesh& mesh);
  // Re-reads one edge from the mesh (after a flip changed it or its neighbour).
  void update(const TriMesh& mesh, OpenMesh::EdgeHandle edge) {
    quads[std::size_t(edge.idx())] = read(mesh, edge);
  }

  std::vector<EdgeQuad> quads;

 private:
  static EdgeQuad read(const TriMesh& mesh, OpenMesh::EdgeHandle edge);
};

}  // namespace hes::pipeline::smooth
