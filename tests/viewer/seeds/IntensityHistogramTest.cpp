// The seed-picking view's histogram: its counts against a brute-force count of the voxels, for
// whole-number volumes (exact for any thresholds) and float ones (exact to a bin), percentiles
// against a sorted copy, and the volumes with nothing to count.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "seeds/IntensityHistogram.h"

namespace {

using hes::pipeline::ImageVolume;
using hes::pipeline::VolumeGeometry;
using hes::seeds::IntensityHistogram;

sg::ref_ptr<ImageVolume> randomVolume(bool whole, unsigned seed) {
  VolumeGeometry g;
  g.dims = {17, 13, 11};
  auto v = ImageVolume::create(g);
  std::mt19937 random(seed);
  std::normal_distribution<float> noise(300.0f, 150.0f);
  for (float& x : v->voxels)
    x = whole ? std::round(noise(random)) : noise(random);
  return v;
}

std::uint64_t bruteCount(const ImageVolume& v, double lo, double hi) {
  std::uint64_t n = 0;
  for (float x : v.voxels)
    n += (x >= lo && x <= hi) ? 1 : 0;
  return n;
}

TEST(IntensityHistogramTest, WholeNumberCountsEqualABruteForceCount) {
  auto volume = randomVolume(true, 7);
  IntensityHistogram h(*volume);
  EXPECT_TRUE(h.exact());
  EXPECT_EQ(h.total(), volume->voxels.size());
  std::mt19937 random(3);
  std::uniform_real_distribution<double> at(-400.0, 1000.0);
  for (int trial = 0; trial < 500; ++trial) {
    double lo = at(random), hi = at(random);
    if (trial % 3 == 0) lo = std::round(lo);  // bounds on whole numbers are inside
    if (trial % 5 == 0) hi = std::round(hi);
    ASSERT_EQ(h.countInside(lo, hi), bruteCount(*volume, lo, hi)) << lo << " " << hi;
  }
  EXPECT_EQ(h.countInside(h.minimum(), h.maximum()), volume->voxels.size());
  EXPECT_EQ(h.countInside(h.maximum() + 0.5, h.maximum() + 10), 0u);
  EXPECT_EQ(h.countInside(500, 100), 0u);
}

TEST(IntensityHistogramTest, FloatCountsAreExactToABin) {
  auto volume = randomVolume(false, 11);
  IntensityHistogram h(*volume);
  EXPECT_FALSE(h.exact());
  const double bin = (h.maximum() - h.minimum()) / double(IntensityHistogram::kBins);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> at(h.minimum(), h.maximum());
  for (int trial = 0; trial < 200; ++trial) {
    double lo = at(random), hi = at(random);
    if (lo > hi) std::swap(lo, hi);
    // Off by no more than the voxels within a bin of either threshold.
    const std::uint64_t counted = h.countInside(lo, hi);
    ASSERT_LE(counted, bruteCount(*volume, lo - bin, hi + bin));
    ASSERT_GE(counted, bruteCount(*volume, lo + bin, hi - bin));
  }
}

TEST(IntensityHistogramTest, PercentilesOfWholeNumbersAreTheSortedVoxels) {
  auto volume = randomVolume(true, 9);
  IntensityHistogram h(*volume);
  std::vector<float> sorted(volume->voxels.begin(), volume->voxels.end());
  std::sort(sorted.begin(), sorted.end());
  for (double p : {1.0, 10.0, 50.0, 90.0, 99.0}) {
    const std::size_t rank = std::size_t(std::ceil(p / 100.0 * double(sorted.size()))) - 1;
    EXPECT_EQ(h.percentile(p), double(sorted[rank])) << p;
  }
  EXPECT_EQ(h.percentile(0.0), double(sorted.front()));
  EXPECT_EQ(h.percentile(100.0), double(sorted.back()));
}

TEST(IntensityHistogramTest, NanVoxelsAreLeftOutAndEmptyVolumesCountNothing) {
  VolumeGeometry g;
  g.dims = {4, 1, 1};
  auto v = ImageVolume::create(g);
  v->voxels[0] = std::numeric_limits<float>::quiet_NaN();
  v->voxels[1] = 3.0f;
  v->voxels[2] = 5.0f;
  v->voxels[3] = std::numeric_limits<float>::infinity();
  IntensityHistogram h(*v);
  EXPECT_EQ(h.total(), 2u);
  EXPECT_EQ(h.countInside(0, 10), 2u);
  EXPECT_EQ(h.countInside(4, 10), 1u);

  auto empty = ImageVolume::create(VolumeGeometry{});
  IntensityHistogram none(*empty);
  EXPECT_EQ(none.total(), 0u);
  EXPECT_EQ(none.countInside(-1e9, 1e9), 0u);
}

}  // namespace
