#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <variant>

#include "DelaunayFlips.h"
#include "LaplacianStep.h"
#include "MeshQuality.h"
#include "pipeline/mesh/SurfaceMesh.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

enum class SmoothingMethod {
  Laplacian,  // the paper's equation (1), `relaxation` per round: shrinks the organ
  Taubin,     // Taubin's lambda|mu pair per round (lambda = relaxation, then mu < -lambda)
};

struct SmoothingOptions {
  int rounds = 25;  // the paper's Table 1
  // ITK's SmoothingQuadEdgeMeshFilter defaults to 1.0 (a full step to the weighted centroid)
  // and its own tests run 10 rounds at 0.1. We take 0.5: the largest step for which every
  // frequency of the normalised Laplacian (eigenvalues k in [0, 2]) is damped without its sign
  // flipping (1 - 0.5 k >= 0), and the lambda for which Taubin's mu = -0.53 is stable. It
  // smooths the marching-cubes terraces in 25 rounds at half of 1.0's shrinkage.
  double relaxation = 0.5;
  smooth::LaplacianWeights weights = smooth::LaplacianWeights::Uniform;
  SmoothingMethod method = SmoothingMethod::Laplacian;
  // Taubin's mu: negative and larger in magnitude than lambda; pass band k_PB = 1/lambda + 1/mu
  // (0.11 for 0.5 / -0.53, Taubin 1995).
  double taubinMu = -0.53;
  bool delaunayFlips = true;  // after every round, as the paper's ITK pipeline does
  smooth::DelaunayFlipOptions flips;
};

struct SmoothingReport {
  int rounds = 0;
  std::size_t flips = 0;
  MeshQuality before, after;

  double volumeBeforeMl() const { return before.volumeMm3 / 1000.0; }
  double volumeAfterMl() const { return after.volumeMm3 / 1000.0; }
  double volumeChangePercent() const {
    return before.volumeMm3 != 0.0 ? 100.0 * (after.volumeMm3 - before.volumeMm3) / before.volumeMm3
                                   : 0.0;
  }
};

// Smooths a triangle mesh in place: per round one Jacobi Laplacian step (two for Taubin), then
// Delaunay-conforming edge flips. Vertex, edge and face counts, closedness and the topology's
// Euler characteristic are kept; border vertices of an open mesh stay put. Deleted elements are
// garbage-collected first. Normals, where the mesh has them, are recomputed at the end;
// per-halfedge texture coordinates do not survive flips (smooth before the uv stage).
class MeshSmoothing {
 public:
  explicit MeshSmoothing(const SmoothingOptions& options = {}) : options_(options) {}

  // Options out of range (rounds < 0, relaxation outside (0, 1], Taubin's mu not < -lambda,
  // a non-finite value), naming the option; nullopt when they are fine.
  static std::optional<sg::Diagnostic> validate(const SmoothingOptions& options);

  // `progress` (may be empty) gets the fraction done after every round; `cancelled` (may be
  // empty) is asked after every round and true stops with an error, the mesh half smoothed.
  std::variant<SmoothingReport, sg::Diagnostic> run(
      TriMesh& mesh, const std::function<void(double)>& progress = {},
      const std::function<bool()>& cancelled = {}) const;

 private:
  SmoothingOptions options_;
};

}  // namespace hes::pipeline
