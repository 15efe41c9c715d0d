#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "Phantom.h"

namespace {

using hes::pipeline::generatePhantom;
using hes::pipeline::Phantom;
using hes::pipeline::PhantomOptions;

const Phantom& defaultPhantom() {
  static const Phantom p = generatePhantom(PhantomOptions{});
  return p;
}

bool inLiver(const Phantom& p, const glm::ivec3& v) {
  return p.truth->geometry.contains(v) && p.truth->at(v.x, v.y, v.z) != 0;
}

TEST(PhantomShape, DefaultGridAndWindow) {
  const Phantom& p = defaultPhantom();
  ASSERT_TRUE(p.image && p.truth);
  EXPECT_EQ(p.image->geometry.dims, glm::ivec3(192, 192, 40));
  EXPECT_EQ(p.image->geometry.spacing, glm::dvec3(1.5, 1.5, 6.0));
  EXPECT_TRUE(p.truth->geometry.sameGrid(p.image->geometry));
  // A T2 liver: a few hundred, and a window a user would pick around it.
  EXPECT_GT(p.lower, 180.0);
  EXPECT_LT(p.upper, 420.0);
  EXPECT_GT(p.upper - p.lower, 40.0);
  for (float v : p.image->voxels) {
    ASSERT_GE(v, 0.0f);
    ASSERT_LE(v, 65535.0f);
    ASSERT_EQ(v, std::round(v));
  }
}

TEST(PhantomShape, WindowIsThePercentilesInsideTheLiver) {
  const Phantom& p = defaultPhantom();
  std::size_t n = 0, below = 0, above = 0;
  for (std::size_t i = 0; i < p.truth->voxels.size(); ++i) {
    if (!p.truth->voxels[i]) continue;
    ++n;
    below += p.image->voxels[i] < p.lower ? 1 : 0;
    above += p.image->voxels[i] > p.upper ? 1 : 0;
  }
  ASSERT_GT(n, 50000u);
  EXPECT_NEAR(double(below) / double(n), 0.02, 0.01);
  EXPECT_NEAR(double(above) / double(n), 0.02, 0.01);
}

TEST(PhantomShape, LiverIsNotASphere) {
  const Phantom& p = defaultPhantom();
  const auto& g = p.truth->geometry;
  glm::dvec3 lo(1e9), hi(-1e9), sum(0.0);
  std::size_t n = 0;
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        if (!p.truth->at(i, j, k)) continue;
        const glm::dvec3 x = g.indexToPhysical(glm::dvec3(i, j, k));
        lo = glm::min(lo, x);
        hi = glm::max(hi, x);
        sum += x;
        ++n;
      }
  ASSERT_GT(n, 0u);
  // Between 0.8 and 2 litres, as a liver.
  const double ml = double(n) * g.spacing.x * g.spacing.y * g.spacing.z / 1000.0;
  EXPECT_GT(ml, 800.0);
  EXPECT_LT(ml, 2000.0);
  const glm::dvec3 extent = hi - lo;
  const double longest = std::max({extent.x, extent.y, extent.z});
  const double shortest = std::min({extent.x, extent.y, extent.z});
  EXPECT_GT(longest / shortest, 1.5);
  // A sphere of the same volume about the centroid covers most of a blob, not of this liver.
  const glm::dvec3 centre = sum / double(n);
  const double radius = std::cbrt(3.0 * ml * 1000.0 / (4.0 * M_PI));
  std::size_t overlap = 0, sphere = 0;
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        if (glm::length(g.indexToPhysical(glm::dvec3(i, j, k)) - centre) > radius) continue;
        ++sphere;
        overlap += p.truth->at(i, j, k) ? 1 : 0;
      }
  const double dice = 2.0 * double(overlap) / double(sphere + n);
  EXPECT_LT(dice, 0.82);
}

TEST(PhantomShape, SeedsInsideTheLiverAndTheWindowWellApart) {
  const Phantom& p = defaultPhantom();
  ASSERT_EQ(p.seeds.size(), 3u);
  const auto& g = p.image->geometry;
  for (const auto& s : p.seeds) {
    ASSERT_TRUE(inLiver(p, s)) << s.x << "," << s.y << "," << s.z;
    const float v = p.image->at(s.x, s.y, s.z);
    EXPECT_GE(v, p.lower);
    EXPECT_LE(v, p.upper);
  }
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = a + 1; b < 3; ++b) {
      const double d = glm::length(g.indexToPhysical(glm::dvec3(p.seeds[a])) -
                                   g.indexToPhysical(glm::dvec3(p.seeds[b])));
      EXPECT_GT(d, 30.0);
    }
}

// Voxels outside the liver with intensities inside the window: partial volume at the boundary,
// and organs of similar intensity beyond it (past the fat plane, 2 to 12 voxels off the liver).
TEST(PhantomShape, NeighboursInsideTheWindowTouchTheLiver) {
  const Phantom& p = defaultPhantom();
  const auto& g = p.image->geometry;
  std::size_t touching = 0, nearby = 0;
  const glm::ivec3 steps[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        if (p.truth->at(i, j, k)) continue;
        const float v = p.image->at(i, j, k);
        if (v < p.lower || v > p.upper) continue;
        for (const auto& s : steps) {
          if (inLiver(p, glm::ivec3(i, j, k) + s)) {
            ++touching;
            break;
          }
        }
        int nearest = 1000;
        for (int dj = -12; dj <= 12; ++dj)
          for (int di = -12; di <= 12; ++di)
            if (inLiver(p, {i + di, j + dj, k}))
              nearest = std::min(nearest, std::max(std::abs(di), std::abs(dj)));
        nearby += nearest >= 2 && nearest <= 12 ? 1 : 0;
      }
  EXPECT_GT(touching, 1000u);
  EXPECT_GT(nearby, 3000u);
}

double meanLiverInColumns(const Phantom& p, double fromFraction, double toFraction) {
  const auto& g = p.truth->geometry;
  int lo = g.dims.x, hi = -1;
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i)
        if (p.truth->at(i, j, k)) {
          lo = std::min(lo, i);
          hi = std::max(hi, i);
        }
  const double a = lo + fromFraction * (hi - lo), b = lo + toFraction * (hi - lo);
  double sum = 0.0;
  std::size_t n = 0;
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = int(std::ceil(a)); i <= int(b); ++i)
        if (p.truth->at(i, j, k)) {
          sum += p.image->at(i, j, k);
          ++n;
        }
  return n ? sum / double(n) : 0.0;
}

TEST(PhantomShape, BiasFieldChangesTheLiverFromRightToLeft) {
  const Phantom& p = defaultPhantom();
  const double right = meanLiverInColumns(p, 0.0, 0.2), left = meanLiverInColumns(p, 0.8, 1.0);
  EXPECT_GT(std::abs(left - right) / right, 0.05) << right << " vs " << left;

  PhantomOptions flat;
  flat.biasStrength = 0.0;
  const Phantom q = generatePhantom(flat);
  const double r2 = meanLiverInColumns(q, 0.0, 0.2), l2 = meanLiverInColumns(q, 0.8, 1.0);
  EXPECT_LT(std::abs(l2 - r2) / r2, 0.03) << r2 << " vs " << l2;
}

// Neighbouring voxels deep in the liver differ by noise alone (the bias is slow).
double neighbourDifferenceSpread(const Phantom& p) {
  const auto& g = p.image->geometry;
  double sum = 0.0;
  std::size_t n = 0;
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 2; j < g.dims.y - 2; ++j)
      for (int i = 2; i < g.dims.x - 2; ++i) {
        bool deep = true;
        for (int d = -2; d <= 2 && deep; ++d)
          deep = p.truth->at(i + d, j, k) && p.truth->at(i, j + d, k);
        if (!deep) continue;
        const double diff = double(p.image->at(i + 1, j, k)) - p.image->at(i, j, k);
        sum += diff * diff;
        ++n;
      }
  return n ? std::sqrt(sum / double(2 * n)) : 0.0;
}

// Outside the body the signal is zero, so the noise is Rayleigh: mean sigma * sqrt(pi / 2).
double meanAir(const Phantom& p) {
  double sum = 0.0;
  std::size_t n = 0;
  for (int k = 0; k < p.image->geometry.dims.z; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        sum += p.image->at(i, j, k);
        ++n;
      }
  return sum / double(n);
}

TEST(PhantomShape, NoiseIsPresentAtTheRequestedLevel) {
  const Phantom& p = defaultPhantom();
  const double sigma = PhantomOptions{}.noiseSigma;
  EXPECT_NEAR(meanAir(p), sigma * std::sqrt(M_PI / 2.0), 0.15 * sigma);
  // Inside the liver too (vessels add a little to the spread).
  EXPECT_GT(neighbourDifferenceSpread(p), 0.8 * sigma);
  EXPECT_LT(neighbourDifferenceSpread(p), 2.0 * sigma);

  PhantomOptions quiet;
  quiet.noiseSigma = 0.0;
  EXPECT_EQ(meanAir(generatePhantom(quiet)), 0.0);
}

TEST(PhantomShape, SameSeedSameVoxelsOtherSeedOtherNoise) {
  const Phantom a = generatePhantom(PhantomOptions{});
  EXPECT_EQ(a.image->voxels, defaultPhantom().image->voxels);
  EXPECT_EQ(a.truth->voxels, defaultPhantom().truth->voxels);
  PhantomOptions other;
  other.seed = 2;
  const Phantom b = generatePhantom(other);
  EXPECT_NE(b.image->voxels, a.image->voxels);
  EXPECT_EQ(b.truth->voxels, a.truth->voxels);
}

TEST(PhantomShape, SmallGridsStillWork) {
  PhantomOptions small;
  small.dims = {48, 48, 10};
  small.spacing = {6.0, 6.0, 24.0};
  const Phantom p = generatePhantom(small);
  EXPECT_EQ(p.image->geometry.dims, glm::ivec3(48, 48, 10));
  EXPECT_GT(std::count(p.truth->voxels.begin(), p.truth->voxels.end(), 1), 100);
  PhantomOptions tiny;
  tiny.dims = {1, 0, -3};
  EXPECT_EQ(generatePhantom(tiny).image->geometry.dims, glm::ivec3(16, 16, 4));
}

}  // namespace
