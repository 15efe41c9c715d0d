#pragma once

#include <cstddef>
#include <optional>
#include <variant>

#include "pipeline/mesh/SurfaceMesh.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

struct RelaxationOptions {
  // Rounds of (a) edge flips that bring valences toward 6 and (b) tangential relaxation.
  int rounds = 8;
  // The fraction of the way to the mean of its neighbours, in its tangent plane, that a vertex
  // moves each round (1: all the way).
  double step = 1.0;
  // A flip or a move is refused when a triangle it makes turns further than arccos of this from
  // the triangle(s) it replaces (0.5: 60 degrees), or is degenerate; so none folds over.
  double minNormalCosine = 0.5;
};

struct RelaxationReport {
  std::size_t flips = 0;
  std::size_t moves = 0;
  std::size_t refusedMoves = 0;  // folded or degenerated a triangle: the vertex stayed
  double minAngleBefore = 0.0;   // the smallest triangle angle, degrees
  double minAngleAfter = 0.0;
  double maxDistance = 0.0;   // the largest distance of a vertex to the surface, mm, at the end
  double volumeBefore = 0.0;  // enclosed volume, mm^3
  double volumeAfter = 0.0;
  double volumeChangePercent() const {
    return volumeBefore != 0.0 ? 100.0 * (volumeAfter - volumeBefore) / volumeBefore : 0.0;
  }
};

// Makes the triangles of a coarse closed surface closer to equilateral without changing its
// triangle count or topology: each round flips edges where that brings the four vertices'
// valences closer to 6 (Botsch and Kobbelt's remeshing), then moves each vertex toward the mean
// of its neighbours within its tangent plane and back onto `surface` (the finer surface it stands
// for) at its closest point there. Unlike Laplacian smoothing it does not shrink the
// surface, since every vertex stays on `surface`.
class TriangleRelaxation {
 public:
  explicit TriangleRelaxation(RelaxationOptions options = {}) : options_(options) {}

  // Relaxes `mesh` in place. A mesh that is not closed, or bad options, give a Diagnostic with
  // the mesh untouched. Face and vertex normals, where the mesh has them, are recomputed.
  std::variant<RelaxationReport, sg::Diagnostic> run(TriMesh& mesh, const TriMesh& surface) const;

 private:
  RelaxationOptions options_;
};

// The smallest angle of any triangle of `mesh`, degrees.
double smallestAngleDegrees(const TriMesh& mesh);

}  // namespace hes::pipeline
