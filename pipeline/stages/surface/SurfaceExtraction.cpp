#include "SurfaceExtraction.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include "ClosedMeshBuilder.h"
#include "GaussianSmoothing.h"
#include "MarchingCubes.h"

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

// The smallest box holding every non-zero voxel (false when there is none), and per slice of
// the grid the number of rows that hold one, which tells the slabs of marching cubes how much
// surface to expect where.
bool nonZeroBounds(const LabelVolume& mask, glm::ivec3& lo, glm::ivec3& hi,
                   std::vector<std::uint32_t>& rowsPerSlice) {
  const VolumeGeometry& g = mask.geometry;
  rowsPerSlice.assign(std::size_t(g.dims.z), 0);
  // Parts of the slices at once: on a CT grid this scan reads tens of megabytes.
  struct Part {
    glm::ivec3 lo, hi;
  };
  constexpr std::size_t kParts = 8;
  std::vector<Part> parts(kParts, Part{g.dims, glm::ivec3(-1)});
  MarchingCubes::forEachSlab(kParts, [&](std::size_t part) {
    Part& p = parts[part];
    const int kBegin = int(std::size_t(g.dims.z) * part / kParts);
    const int kEnd = int(std::size_t(g.dims.z) * (part + 1) / kParts);
    for (int k = kBegin; k < kEnd; ++k) {
      for (int j = 0; j < g.dims.y; ++j) {
        const std::uint8_t* row = mask.voxels.data() + g.index(0, j, k);
        const std::uint8_t* end = row + g.dims.x;
        // Most rows are empty: an OR over the whole row, which the compiler vectorises, finds
        // them without a branch per voxel.
        std::uint8_t any = 0;
        for (int i = 0; i < g.dims.x; ++i)
          any |= row[i];
        if (any == 0) continue;
        const std::uint8_t* first = std::find_if(row, end, [](std::uint8_t v) { return v != 0; });
        const std::uint8_t* last = end - 1;
        while (*last == 0)
          --last;
        ++rowsPerSlice[std::size_t(k)];
        p.lo = glm::min(p.lo, glm::ivec3(int(first - row), j, k));
        p.hi = glm::max(p.hi, glm::ivec3(int(last - row), j, k));
      }
    }
  });
  lo = g.dims;
  hi = glm::ivec3(-1);
  for (const Part& p : parts) {
    lo = glm::min(lo, p.lo);
    hi = glm::max(hi, p.hi);
  }
  return hi.x >= 0;
}

}  // namespace

std::variant<sg::ref_ptr<SurfaceMesh>, sg::Diagnostic> extractSurface(
    const LabelVolume& mask, const SurfaceOptions& options) {
  if (auto problem = checkInputs(mask, options)) return error(*problem);
  glm::ivec3 lo, hi;
  std::vector<std::uint32_t> rowsPerSlice;
  if (!nonZeroBounds(mask, lo, hi, rowsPerSlice)) return error("no voxels in the mask");
  // Box slice k is grid slice boxLo.z + k.
  const auto workFrom = [&](int boxLoZ, int depth) {
    std::vector<std::uint32_t> work(std::size_t(depth), 0);
    for (int k = 0; k < depth; ++k) {
      const int z = boxLoZ + k;
      if (z >= 0 && z < mask.geometry.dims.z) work[std::size_t(k)] = rowsPerSlice[std::size_t(z)];
    }
    return work;
  };

  const MarchingCubes marchingCubes(mask.geometry, options.isoValue);
  SlabbedTriangles slabs;
  if (options.smoothingSigmaMm > 0.0) {
    // The blur spreads the mask by the kernel's radius: extract over that larger box.
    const glm::ivec3 r = GaussianSmoothing::radius(mask.geometry, options.smoothingSigmaMm);
    const glm::ivec3 boxLo = lo - r, boxSize = hi - lo + 1 + 2 * r;
    // Each slab streams through a blur of its own.
    slabs = marchingCubes.extractSlabs(
        boxLo, boxSize,
        [&]() -> MarchingCubes::SliceSource {
          auto smoothing =
              std::make_shared<GaussianSmoothing>(mask, options.smoothingSigmaMm, boxLo, boxSize);
          return [smoothing](int k, float* samples, std::ptrdiff_t stride) {
            smoothing->slice(k, samples, stride);
          };
        },
        0, workFrom(boxLo.z, boxSize.z));
    if (slabs.triangleCount == 0) {
      return error("the smoothed mask stays below the iso value " +
                   std::to_string(options.isoValue) + ": the mask is too thin for a sigma of " +
                   std::to_string(options.smoothingSigmaMm) + " mm");
    }
  } else {
    const glm::ivec3 boxSize = hi - lo + 1;
    slabs = marchingCubes.extractSlabs(
        lo, boxSize,
        [&]() -> MarchingCubes::SliceSource {
          return [&mask, lo, boxSize](int k, float* samples, std::ptrdiff_t stride) {
            for (int j = 0; j < boxSize.y; ++j) {
              const std::uint8_t* row =
                  mask.voxels.data() + mask.geometry.index(lo.x, lo.y + j, lo.z + k);
              float* out = samples + j * stride;
              for (int i = 0; i < boxSize.x; ++i)
                out[i] = row[i] ? 1.0f : 0.0f;
            }
          };
        },
        0, workFrom(lo.z, boxSize.z));
  }
  std::string failure;
  auto surface = ClosedMeshBuilder::build(slabs, failure);
  if (!surface) return error(failure);
  return surface;
}

}  // namespace hes::pipeline
