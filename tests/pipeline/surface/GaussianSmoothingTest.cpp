#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "GaussianSmoothing.h"

namespace hp = hes::pipeline;

TEST(GaussianSmoothing, KernelIsNormalisedAndTruncatedAtThreeSigma) {
  for (const double sigma : {0.5, 1.0, 1.7, 3.0}) {
    const auto w = hp::GaussianSmoothing::kernel(sigma);
    EXPECT_EQ(w.size(), 2 * std::size_t(std::ceil(3.0 * sigma)) + 1);
    EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-6);
    const std::size_t r = w.size() / 2;
    EXPECT_NEAR(w[r + 1] / w[r], std::exp(-0.5 / (sigma * sigma)), 1e-6);
    EXPECT_FLOAT_EQ(w[r - 1], w[r + 1]);
  }
  EXPECT_EQ(hp::GaussianSmoothing::kernel(0.0), std::vector<float>{1.0f});
}

TEST(GaussianSmoothing, RadiusFollowsEachAxisSpacing) {
  hp::VolumeGeometry grid;
  grid.dims = {4, 4, 4};
  grid.spacing = {0.5, 1.0, 2.5};
  const glm::ivec3 r = hp::GaussianSmoothing::radius(grid, 1.0);
  EXPECT_EQ(r, glm::ivec3(6, 3, 2));  // sigma 2, 1 and 0.4 voxels
}

// One voxel blurs into the product of the three 1-D kernels, mass kept, centred where it was,
// even when the box reaches past the grid.
TEST(GaussianSmoothing, OneVoxelBecomesTheSeparableKernel) {
  hp::VolumeGeometry grid;
  grid.dims = {3, 3, 3};
  grid.spacing = {1.0, 0.5, 2.0};
  grid.origin = {5.0, 6.0, 7.0};
  auto mask = hp::LabelVolume::create(grid, std::uint8_t(0));
  mask->at(1, 1, 1) = 255;
  const glm::ivec3 r = hp::GaussianSmoothing::radius(grid, 1.0);
  const glm::ivec3 lo = glm::ivec3(1) - r - 1, size = 2 * r + 3;
  const auto field = hp::GaussianSmoothing::apply(*mask, 1.0, lo, size);
  ASSERT_EQ(field->geometry.dims, size);
  const glm::dvec3 o = field->geometry.origin, expectedOrigin = grid.indexToPhysical(lo);
  EXPECT_NEAR(glm::length(o - expectedOrigin), 0.0, 1e-12);
  const double total = std::accumulate(field->voxels.begin(), field->voxels.end(), 0.0);
  EXPECT_NEAR(total, 1.0, 1e-5);
  const auto wx = hp::GaussianSmoothing::kernel(1.0), wy = hp::GaussianSmoothing::kernel(2.0),
             wz = hp::GaussianSmoothing::kernel(0.5);
  for (const glm::ivec3 d :
       {glm::ivec3(0), glm::ivec3(1, 0, 0), glm::ivec3(2, -3, 1), glm::ivec3(-3, 6, -2)}) {
    const glm::ivec3 at = glm::ivec3(1) + d - lo;
    EXPECT_NEAR(field->at(at.x, at.y, at.z), wx[d.x + r.x] * wy[d.y + r.y] * wz[d.z + r.z], 1e-7);
  }
  // Beyond the kernel's reach the field is exactly 0.
  EXPECT_EQ(field->at(0, 0, 0), 0.0f);
}

TEST(GaussianSmoothing, ASolidBlockStaysOneInsideAndHalfAtItsFaces) {
  hp::VolumeGeometry grid;
  grid.dims = {30, 30, 30};
  auto mask = hp::LabelVolume::create(grid, std::uint8_t(0));
  for (int k = 0; k < 30; ++k) {
    for (int j = 0; j < 30; ++j) {
      for (int i = 15; i < 30; ++i)
        mask->at(i, j, k) = 1;
    }
  }
  const auto field = hp::GaussianSmoothing::apply(*mask, 1.5);
  EXPECT_NEAR(field->at(22, 15, 15), 1.0, 1e-5);
  EXPECT_NEAR(field->at(3, 15, 15), 0.0, 1e-7);
  // A straight boundary between voxels 14 and 15: symmetric about it.
  EXPECT_NEAR(field->at(14, 15, 15) + field->at(15, 15, 15), 1.0, 1e-5);
  EXPECT_LT(field->at(14, 15, 15), 0.5f);
}

// A box smaller than the kernel's reach still sees the voxels outside it.
TEST(GaussianSmoothing, ASubBoxMatchesTheSameVoxelsOfTheWholeGrid) {
  hp::VolumeGeometry grid;
  grid.dims = {20, 18, 16};
  grid.spacing = {0.8, 1.0, 1.5};
  auto mask = hp::LabelVolume::create(grid, std::uint8_t(0));
  std::uint32_t state = 17;
  for (auto& v : mask->voxels) {
    state = state * 1664525u + 1013904223u;
    v = (state >> 28) < 6 ? 1 : 0;
  }
  const auto whole = hp::GaussianSmoothing::apply(*mask, 1.2);
  const glm::ivec3 lo(5, 4, 3), size(7, 6, 5);
  const auto part = hp::GaussianSmoothing::apply(*mask, 1.2, lo, size);
  for (int k = 0; k < size.z; ++k) {
    for (int j = 0; j < size.y; ++j) {
      for (int i = 0; i < size.x; ++i) {
        ASSERT_NEAR(part->at(i, j, k), whole->at(lo.x + i, lo.y + j, lo.z + k), 1e-6);
      }
    }
  }
  // Interior voxels of a random mask are a real average: neither 0 nor 1 everywhere.
  EXPECT_GT(whole->at(10, 9, 8), 0.05f);
  EXPECT_LT(whole->at(10, 9, 8), 0.95f);
}
