#include "GaussianSmoothing.h"

#include <algorithm>
#include <cmath>

#include "ParallelFor.h"

namespace hes::pipeline::levelset {

VoxelBuffer<float> gaussianSmooth(const VoxelBuffer<float>& voxels, glm::ivec3 dims,
                                  glm::dvec3 spacing, double sigmaMm, int threads) {
  VoxelBuffer<float> a = voxels, b(voxels.size());
  if (sigmaMm <= 0.0) return a;
  std::size_t stride[3] = {1, std::size_t(dims.x), std::size_t(dims.x) * std::size_t(dims.y)};
  for (int axis = 0; axis < 3; ++axis) {
    double sigma = sigmaMm / spacing[axis];
    if (sigma < 1.0 / 3.0 || dims[axis] < 2) continue;
    int radius = int(std::ceil(3.0 * sigma));
    VoxelBuffer<float> kernel(std::size_t(2 * radius + 1));
    double sum = 0.0;
    for (int t = -radius; t <= radius; ++t)
      sum += std::exp(-0.5 * t * t / (sigma * sigma));
    for (int t = -radius; t <= radius; ++t)
      kernel[std::size_t(t + radius)] = float(std::exp(-0.5 * t * t / (sigma * sigma)) / sum);
    const int n = dims[axis];
    if (axis == 0) {
      parallelFor(std::size_t(dims.y) * dims.z, threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t l = begin; l < end; ++l) {
          const float* in = &a[l * stride[1]];
          float* out = &b[l * stride[1]];
          for (int p = 0; p < n; ++p) {
            float acc = 0.0f;
            for (int t = -radius; t <= radius; ++t)
              acc += kernel[std::size_t(t + radius)] * in[std::clamp(p + t, 0, n - 1)];
            out[p] = acc;
          }
        }
      });
    } else {
      // Along j or k, whole rows of i are weighted and summed: contiguous and vectorisable.
      const int other = axis == 1 ? 2 : 1;
      const std::size_t rowCount = std::size_t(n) * std::size_t(dims[other]);
      parallelFor(rowCount, threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t r = begin; r < end; ++r) {
          int p = int(r % std::size_t(n));
          std::size_t base = (r / std::size_t(n)) * stride[other];
          float* out = &b[base + std::size_t(p) * stride[axis]];
          std::fill(out, out + dims.x, 0.0f);
          for (int t = -radius; t <= radius; ++t) {
            float w = kernel[std::size_t(t + radius)];
            const float* in = &a[base + std::size_t(std::clamp(p + t, 0, n - 1)) * stride[axis]];
            for (int i = 0; i < dims.x; ++i)
              out[i] += w * in[i];
          }
        }
      });
    }
    std::swap(a, b);
  }
  return a;
}

}  // namespace hes::pipeline::levelset
