#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "EdgeQuads.h"
#include "pipeline/mesh/SurfaceMesh.h"

namespace hes::pipeline::smooth {

struct DelaunayFlipOptions {
  // A pass tries every edge queued by the pass before (the first: every edge); flips on a curved
  // surface need not settle as they do in the plane, so the passes are capped.
  int maxPasses = 50;
  // A flip is refused when the two new triangles would meet at more than this angle between
  // their normals: it would cut a ridge or fill a valley rather than re-triangulate a surface.
  double maxDihedralDeg = 45.0;
};

// Lawson's edge flips towards an (intrinsic, approximately) Delaunay surface triangulation, the
// role of ITK's DelaunayConformingQuadEdgeMeshFilter: an edge is flipped when the two angles
// opposite it sum to more than pi, if OpenMesh's is_flip_ok allows it (not a border, the new
// edge not already there), neither new triangle is degenerate or faces against the old pair,
// and the new dihedral is within the cap. Vertex, edge and face counts never change.
// The work arrays are kept between calls, so one object serves every round.
class DelaunayFlips {
 public:
  explicit DelaunayFlips(const DelaunayFlipOptions& options = {}) : options_(options) {}

  // Flips until no edge needs it or the pass cap is hit; returns the number of flips. `edges`
  // must describe `mesh` (EdgeQuads::build) and is kept up to date with every flip.
  std::size_t run(TriMesh& mesh, EdgeQuads& edges);
  std::size_t run(TriMesh& mesh);
  int lastPasses() const { return passes_; }

  // Whether the angles opposite the edge sum to more than pi (plus a small tolerance, so that
  // four cocircular points are left alone rather than flipped back and forth). Border: false.
  static bool violates(const TriMesh& mesh, OpenMesh::EdgeHandle edge);
  static std::size_t countViolations(const TriMesh& mesh);

 private:
  bool flipAllowed(const TriMesh& mesh, OpenMesh::EdgeHandle edge, const EdgeQuad& quad) const;

  DelaunayFlipOptions options_;
  std::vector<std::uint32_t> current_, next_;
  std::vector<std::uint8_t> queued_;
  int passes_ = 0;
};

}  // namespace hes::pipeline::smooth
