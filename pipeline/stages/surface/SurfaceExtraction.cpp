#include "SurfaceExtraction.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include "FlyingEdges.h"
#include "GaussianSmoothing.h"

namespace hes::pipeline {

namespace {

constexpr const char* kWhere = "surface";

sg::Diagnostic error(std::string message) {
  return sg::Diagnostic::inFile(kWhere, std::move(message));
}

std::optional<std::string> checkInputs(const LabelVolume& mask, const SurfaceOptions& options) {
  const VolumeGeometry& g = mask.geometry;
  if (g.dims.x <= 0 || g.dims.y <= 0 || g.dims.z <= 0) return "the mask's grid has no voxels";
  if (mask.voxels.size() != g.voxelCount()) {
    return "the mask holds " + std::to_string(mask.voxels.size()) + " voxels but its grid has " +
           std::to_string(g.voxelCount());
  }
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(g.spacing[a]) || !(g.spacing[a] > 0.0)) {
      return "the mask's voxel spacing must be positive and finite";
    }
    if (!std::isfinite(g.origin[a])) return "the mask's origin is not finite";
  }
  const double det = glm::determinant(g.direction);
  if (!std::isfinite(det) || std::abs(det) < 1e-9) return "the mask's direction matrix is singular";
  if (!std::isfinite(options.isoValue) || !(options.isoValue > 0.0) || !(options.isoValue < 1.0)) {
    return "the iso value must lie strictly between 0 and 1";
  }
  if (!std::isfinite(options.smoothingSigmaMm) || options.smoothingSigmaMm < 0.0) {
    return "the smoothing sigma must be zero or a positive number of millimetres";
  }
  // A blur wider than this smears any liver into a ball and the padded box past any memory.
  constexpr double kMaxSigmaVoxels = 32.0;
  for (int a = 0; a < 3; ++a) {
    if (options.smoothingSigmaMm / g.spacing[a] > kMaxSigmaVoxels) {
      return "the smoothing sigma of " + std::to_string(options.smoothingSigmaMm) +
             " mm spans more than 32 voxels";
    }
  }
  return std::nullopt;
}

// The smallest box holding every non-zero voxel; false when there is none.
bool nonZeroBounds(const LabelVolume& mask, glm::ivec3& lo, glm::ivec3& hi) {
  const VolumeGeometry& g = mask.geometry;
  lo = g.dims;
  hi = glm::ivec3(-1);
  for (int k = 0; k < g.dims.z; ++k) {
    for (int j = 0; j < g.dims.y; ++j) {
      const std::uint8_t* row = mask.voxels.data() + g.index(0, j, k);
      const std::uint8_t* end = row + g.dims.x;
      const std::uint8_t* first = std::find_if(row, end, [](std::uint8_t v) { return v != 0; });
      if (first == end) continue;
      const std::uint8_t* last = end - 1;
      while (*last == 0)
        --last;
      lo = glm::min(lo, glm::ivec3(int(first - row), j, k));
      hi = glm::max(hi, glm::ivec3(int(last - row), j, k));
    }
  }
  return hi.x >= 0;
}

}  // namespace

std::variant<sg::ref_ptr<SurfaceMesh>, sg::Diagnostic> extractSurface(
    const LabelVolume& mask, const SurfaceOptions& options) {
  if (auto problem = checkInputs(mask, options)) return error(*problem);
  std::string failure;
  sg::ref_ptr<SurfaceMesh> surface;
  if (options.smoothingSigmaMm > 0.0) {
    glm::ivec3 lo, hi;
    if (!nonZeroBounds(mask, lo, hi)) return error("no voxels in the mask");
    // The blur spreads the mask by the kernel's radius: extract over that larger box, each run
    // of slices streaming through a blur of its own.
    const glm::ivec3 r = GaussianSmoothing::radius(mask.geometry, options.smoothingSigmaMm);
    const glm::ivec3 boxLo = lo - r, boxSize = hi - lo + 1 + 2 * r;
    surface = FlyingEdges::extractField(
        mask.geometry, options.isoValue, boxLo, boxSize,
        [&]() -> FlyingEdges::SliceSource {
          auto smoothing =
              std::make_shared<GaussianSmoothing>(mask, options.smoothingSigmaMm, boxLo, boxSize);
          return [smoothing](int k, float* samples, std::ptrdiff_t stride) {
            smoothing->slice(k, samples, stride);
          };
        },
        failure);
    if (surface && surface->mesh.n_faces() == 0) {
      return error("the smoothed mask stays below the iso value " +
                   std::to_string(options.isoValue) + ": the mask is too thin for a sigma of " +
                   std::to_string(options.smoothingSigmaMm) + " mm");
    }
  } else {
    surface = FlyingEdges::extractMask(mask, options.isoValue, failure);
    if (surface && surface->mesh.n_faces() == 0) return error("no voxels in the mask");
  }
  if (!surface) return error(failure);
  return surface;
}

}  // namespace hes::pipeline
