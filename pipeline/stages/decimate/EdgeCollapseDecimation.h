#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "pipeline/mesh/SurfaceMesh.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

enum class DecimationMethod {
  // The paper's method, as ITK's SquaredEdgeLengthDecimationQuadEdgeMeshFilter: the shortest edge
  // first, the surviving vertex at the edge's midpoint.
  EdgeLength,
  // Garland and Heckbert (1997): the edge whose merged quadric has the least error at its
  // minimiser first, the surviving vertex at that minimiser.
  Quadric,
};
const char* toString(DecimationMethod method);  // "edge-length", "quadric"
std::optional<DecimationMethod> parseDecimationMethod(const std::string& text);

struct DecimationOptions {
  DecimationMethod method = DecimationMethod::EdgeLength;
  // The exact triangle count of the result: even (a collapse on a closed surface removes two),
  // at least 4 and at most the input's count.
  std::size_t targetTriangles = 12000;
  // A collapse is refused when it turns the normal of any triangle that stays by more than
  // arccos(minNormalCosine) (0.2: about 78 degrees), leaves a triangle degenerate, or leaves one
  // more than about 73 degrees from the input's mean normal over the regions its corners stand
  // for (which bounds the drift of many small turns); so no triangle folds over.
  double minNormalCosine = 0.2;
  // Told the fraction of the collapses done (0..1); may be empty.
  std::function<void(double)> progress;
  // Asked with every progress report; true stops the decimation with an error. May be empty.
  std::function<bool()> cancelled;
};

struct DecimationReport {
  std::size_t trianglesIn = 0;
  std::size_t trianglesOut = 0;
  std::size_t collapses = 0;
  // Candidates taken from the queue and refused (link condition, a normal turned too far, a
  // degenerate triangle); they return to the queue when their neighbourhood changes.
  std::size_t rejectedCollapses = 0;
  double volumeIn = 0.0;  // enclosed volume, mm^3
  double volumeOut = 0.0;
  double volumeChangePercent() const {
    return volumeIn != 0.0 ? 100.0 * (volumeOut - volumeIn) / volumeIn : 0.0;
  }
};

// Edge-collapse decimation of a closed triangle surface to an exact triangle count. Candidates
// wait in an indexed heap keyed by edge (CollapseQueue), quadrics and region normals in flat
// arrays by vertex; OpenMesh does the topology (is_collapse_ok for the link condition, collapse,
// garbage_collection). The result is still closed and manifold, has
// the input's Euler characteristic, and no triangle flipped.
class EdgeCollapseDecimation {
 public:
  explicit EdgeCollapseDecimation(DecimationOptions options = {}) : options_(std::move(options)) {}

  // Decimates `mesh` in place. A mesh that is not closed or not manifold, non-finite points, or
  // a target that is odd, below 4 or above the input's count give a Diagnostic with the mesh
  // untouched. A target that cannot be reached because no collapse is legal any more gives a
  // Diagnostic too, with the mesh left valid at the count reached. Face and vertex normals, where
  // the mesh has them, are recomputed.
  std::variant<DecimationReport, sg::Diagnostic> run(TriMesh& mesh) const;

 private:
  DecimationOptions options_;
};

}  // namespace hes::pipeline
