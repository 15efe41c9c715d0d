#include "DistanceTransform.h"

#include <algorithm>
#include <limits>

#include "ParallelFor.h"

namespace hes::pipeline::levelset {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// One 1D pass: out[p] = min_q f[q] + (h (p - q))^2 by the lower envelope of parabolas.
void transformLine(const float* f, float* out, int n, float h2, int* v, float* z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    float fq = f[q] + h2 * float(q) * float(q);
    float s = 0.0f;
    while (k >= 0) {
      int p = v[k];
      s = (fq - (f[p] + h2 * float(p) * float(p))) / (2.0f * h2 * float(q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInf : s;
  }
  if (k < 0) {
    for (int p = 0; p < n; ++p)
      out[p] = kInf;
    return;
  }
  int j = 0;
  for (int p = 0; p < n; ++p) {
    while (j < k && z[j + 1] < float(p))
      ++j;
    float d = float(p - v[j]);
    out[p] = f[v[j]] + h2 * d * d;
  }
}

// Runs transformLine along `axis` over every line of the volume. Along j and k, lines are
// gathered in groups of consecutive i so that each cache line fetched serves 16 lines.
void passAlong(VoxelBuffer<float>& d, glm::ivec3 dims, int axis, float h, int threads) {
  const int n = dims[axis];
  const std::size_t stride[3] = {1, std::size_t(dims.x), std::size_t(dims.x) * std::size_t(dims.y)};
  constexpr int kGroup = 16;
  const int group = axis == 0 ? 1 : kGroup;
  const int other = axis == 2 ? 1 : 2;  // the axis that is neither i nor `axis`
  const std::size_t groupsPerRow =
      axis == 0 ? std::size_t(dims.y) : (std::size_t(dims.x) + group - 1) / group;
  const std::size_t rows = axis == 0 ? std::size_t(dims.z) : std::size_t(dims[other]);
  parallelFor(groupsPerRow * rows, threads, [&](std::size_t begin, std::size_t end) {
    VoxelBuffer<float> f(std::size_t(n) * group), out(static_cast<std::size_t>(n)),
        z(std::size_t(n) + 1);
    std::vector<int> v(static_cast<std::size_t>(n));
    for (std::size_t g = begin; g < end; ++g) {
      std::size_t base;
      int width;
      if (axis == 0) {
        base = (g % groupsPerRow) * stride[1] + (g / groupsPerRow) * stride[2];
        width = 1;
      } else {
        int i0 = int(g % groupsPerRow) * group;
        width = std::min(group, dims.x - i0);
        base = std::size_t(i0) + (g / groupsPerRow) * stride[other];
      }
      for (int p = 0; p < n; ++p) {
        const float* src = &d[base + std::size_t(p) * stride[axis]];
        for (int l = 0; l < width; ++l)
          f[std::size_t(l) * n + p] = src[l];
      }
      for (int l = 0; l < width; ++l) {
        transformLine(&f[std::size_t(l) * n], out.data(), n, h * h, v.data(), z.data());
        std::copy(out.begin(), out.end(), f.begin() + std::ptrdiff_t(l) * n);
      }
      for (int p = 0; p < n; ++p) {
        float* dst = &d[base + std::size_t(p) * stride[axis]];
        for (int l = 0; l < width; ++l)
          dst[l] = f[std::size_t(l) * n + p];
      }
    }
  });
}

}  // namespace

VoxelBuffer<float> squaredDistanceTo(const VoxelBuffer<std::uint8_t>& mask, glm::ivec3 dims,
                                     glm::dvec3 spacing, std::uint8_t value, int threads) {
  VoxelBuffer<float> d(mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i)
    d[i] = mask[i] == value ? 0.0f : kInf;
  for (int axis = 0; axis < 3; ++axis)
    passAlong(d, dims, axis, float(spacing[axis]), threads);
  return d;
}

}  // namespace hes::pipeline::levelset
