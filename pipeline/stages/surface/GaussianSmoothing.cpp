#include "GaussianSmoothing.h"

#include <algorithm>
#include <cmath>

namespace hes::pipeline {

namespace {

// Below this many voxels the kernel's side weights vanish in float precision anyway.
constexpr double kNegligibleSigma = 0.05;

// out[i] += w * in[i] for n values.
void addScaled(const float* __restrict in, float* __restrict out, std::size_t n, float w) {
  for (std::size_t i = 0; i < n; ++i)
    out[i] += w * in[i];
}

int radiusOf(const std::vector<float>& w) {
  return static_cast<int>(w.size() / 2);
}

}  // namespace

std::vector<float> GaussianSmoothing::kernel(double sigmaVoxels) {
  if (!(sigmaVoxels > kNegligibleSigma)) return {1.0f};
  const int r = static_cast<int>(std::ceil(3.0 * sigmaVoxels));
  std::vector<double> w(2 * r + 1);
  double sum = 0.0;
  for (int t = -r; t <= r; ++t) {
    w[t + r] = std::exp(-0.5 * (t * t) / (sigmaVoxels * sigmaVoxels));
    sum += w[t + r];
  }
  std::vector<float> out(w.size());
  for (std::size_t i = 0; i < w.size(); ++i)
    out[i] = static_cast<float>(w[i] / sum);
  return out;
}

glm::ivec3 GaussianSmoothing::radius(const VolumeGeometry& grid, double sigmaMm) {
  glm::ivec3 r;
  for (int a = 0; a < 3; ++a)
    r[a] = radiusOf(kernel(sigmaMm / grid.spacing[a]));
  return r;
}

GaussianSmoothing::GaussianSmoothing(const LabelVolume& mask, double sigmaMm, const glm::ivec3& lo,
                                     const glm::ivec3& size)
    : mask_(mask),
      lo_(lo),
      size_(size),
      wx_(kernel(sigmaMm / mask.geometry.spacing.x)),
      wy_(kernel(sigmaMm / mask.geometry.spacing.y)),
      wz_(kernel(sigmaMm / mask.geometry.spacing.z)),
      r_(radiusOf(wx_), radiusOf(wy_), radiusOf(wz_)),
      sliceSize_(std::size_t(size.x) * std::size_t(size.y)),
      line_(std::size_t(size.x + 2 * r_.x)),
      rows_(std::size_t(size.x) * std::size_t(size.y + 2 * r_.y)),
      rowUsed_(std::size_t(size.y + 2 * r_.y)),
      ring_(sliceSize_ * std::size_t(2 * r_.z + 1)),
      slotUsed_(std::size_t(2 * r_.z + 1), 0),
      nextSlice_(lo.z - r_.z) {}

bool GaussianSmoothing::blurSlice(int z) {
  const VolumeGeometry& grid = mask_.geometry;
  if (z < 0 || z >= grid.dims.z) return false;
  // Along x, for every row the y kernel will read.
  const int i0 = std::max(lo_.x - r_.x, 0), i1 = std::min(lo_.x + size_.x + r_.x, grid.dims.x);
  bool any = false;
  for (int row = 0; row < size_.y + 2 * r_.y; ++row) {
    const int j = lo_.y - r_.y + row;
    rowUsed_[row] = 0;
    if (j < 0 || j >= grid.dims.y || i0 >= i1) continue;
    const std::uint8_t* mask = mask_.voxels.data() + grid.index(0, j, z);
    if (std::all_of(mask + i0, mask + i1, [](std::uint8_t v) { return v == 0; })) continue;
    std::fill(line_.begin(), line_.end(), 0.0f);
    for (int i = i0; i < i1; ++i)
      line_[i - (lo_.x - r_.x)] = mask[i] ? 1.0f : 0.0f;
    float* out = rows_.data() + std::size_t(row) * size_.x;
    std::fill(out, out + size_.x, 0.0f);
    for (std::size_t t = 0; t < wx_.size(); ++t)
      addScaled(line_.data() + t, out, size_.x, wx_[t]);
    rowUsed_[row] = 1;
    any = true;
  }
  if (!any) return false;
  // Along y, into the ring.
  float* slot = ring_.data() + std::size_t(z % (2 * r_.z + 1)) * sliceSize_;
  std::fill(slot, slot + sliceSize_, 0.0f);
  for (int j = 0; j < size_.y; ++j) {
    for (int t = 0; t <= 2 * r_.y; ++t) {
      if (!rowUsed_[j + t]) continue;
      addScaled(rows_.data() + std::size_t(j + t) * size_.x, slot + std::size_t(j) * size_.x,
                size_.x, wy_[t]);
    }
  }
  return true;
}

void GaussianSmoothing::slice(int k, float* out, std::ptrdiff_t rowStride) {
  const int window = 2 * r_.z + 1;
  const int z = lo_.z + k;
  // Slices that slid out of the window were never blurred if a skipped k jumped past them.
  nextSlice_ = std::max(nextSlice_, z - r_.z);
  for (; nextSlice_ <= z + r_.z; ++nextSlice_) {
    const int at = ((nextSlice_ % window) + window) % window;
    slotUsed_[at] = blurSlice(nextSlice_) ? 1 : 0;
  }
  for (int j = 0; j < size_.y; ++j)
    std::fill(out + j * rowStride, out + j * rowStride + size_.x, 0.0f);
  for (int t = -r_.z; t <= r_.z; ++t) {
    const int zz = z + t;
    const int at = ((zz % window) + window) % window;
    if (zz < 0 || zz >= mask_.geometry.dims.z || !slotUsed_[at]) continue;
    const float* s = ring_.data() + std::size_t(at) * sliceSize_;
    for (int j = 0; j < size_.y; ++j) {
      addScaled(s + std::size_t(j) * size_.x, out + j * rowStride, size_.x, wz_[t + r_.z]);
    }
  }
}

sg::ref_ptr<ImageVolume> GaussianSmoothing::apply(const LabelVolume& mask, double sigmaMm,
                                                  const glm::ivec3& lo, const glm::ivec3& size) {
  VolumeGeometry box = mask.geometry;
  box.dims = size;
  box.origin = mask.geometry.indexToPhysical(glm::dvec3(lo));
  auto result = ImageVolume::create(box, 0.0f);
  GaussianSmoothing smoothing(mask, sigmaMm, lo, size);
  for (int k = 0; k < size.z; ++k) {
    smoothing.slice(k, result->voxels.data() + box.index(0, 0, k), size.x);
  }
  return result;
}

sg::ref_ptr<ImageVolume> GaussianSmoothing::apply(const LabelVolume& mask, double sigmaMm) {
  return apply(mask, sigmaMm, glm::ivec3(0), mask.geometry.dims);
}

}  // namespace hes::pipeline
