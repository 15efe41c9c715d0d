#include <gtest/gtest.h>

#include <random>

#include "DistanceTransform.h"
#include "MaskOps.h"
#include "SharedCase.h"
#include "ThresholdLevelSet.h"
#include "hes_test/TestEnvironment.h"

namespace {
using namespace hes::pipeline;
using Mask = VoxelBuffer<std::uint8_t>;

// Two balls of radius r whose centres lie 2a apart along x, on a 1 mm grid: the neck's depth
// is sqrt(r^2 - a^2), each ball's deepest point r.
Mask twoBalls(glm::ivec3 d, double r, double a) {
  Mask m(std::size_t(d.x) * std::size_t(d.y) * std::size_t(d.z), 0);
  const glm::dvec3 c(d.x / 2.0, d.y / 2.0, d.z / 2.0);
  for (int k = 0; k < d.z; ++k)
    for (int j = 0; j < d.y; ++j)
      for (int i = 0; i < d.x; ++i) {
        glm::dvec3 x(i, j, k);
        bool in = glm::distance(x, c - glm::dvec3(a, 0, 0)) <= r ||
                  glm::distance(x, c + glm::dvec3(a, 0, 0)) <= r;
        m[(std::size_t(k) * std::size_t(d.y) + std::size_t(j)) * std::size_t(d.x) +
          std::size_t(i)] = in;
      }
  return m;
}

// How many voxels of the core stay 6-connected to the left ball's centre, and to the right's.
std::pair<std::size_t, std::size_t> splitSides(double a, double ratio, std::size_t* removed) {
  const glm::ivec3 d(64, 32, 32);
  Mask m = twoBalls(d, 12.0, a);
  auto depth = levelset::squaredDistanceTo(m, d, glm::dvec3(1.0), 0, 1);
  Mask core(m.size());
  for (std::size_t q = 0; q < m.size(); ++q)
    core[q] = depth[q] > 9.0f;  // deeper than 3 mm, as the opening's erosion
  *removed = levelset::splitAtNecks(core, depth, d, ratio);
  Mask left = core, right = core;
  const int l = int(32 - a), r = int(32 + a);
  return {levelset::keepComponentsWithSeeds(left, d, {{l, 16, 16}}),
          levelset::keepComponentsWithSeeds(right, d, {{r, 16, 16}})};
}

TEST(NeckSplit, SeparatesBallsJoinedByAThinNeck) {
  std::size_t removed = 0;
  // a / r = 0.8: the neck is 0.6 times as deep as either ball.
  auto [left, right] = splitSides(9.6, 0.75, &removed);
  EXPECT_GT(removed, 0u);
  EXPECT_GT(left, 500u);
  EXPECT_GT(right, 500u);
  EXPECT_LT(left, 2 * right);  // the left ball alone, not both
  Mask probe = twoBalls({64, 32, 32}, 12.0, 9.6);
  std::size_t all = 0;
  for (auto v : probe)
    all += v;
  EXPECT_LT(left + right, all);
}

TEST(NeckSplit, KeepsABroadJoinAndATaperingShape) {
  std::size_t removed = 0;
  // a / r = 0.4: the neck is 0.92 times as deep as the balls, one body.
  auto [left, right] = splitSides(4.8, 0.75, &removed);
  EXPECT_EQ(left, right);  // both centres in one component
  EXPECT_EQ(removed, 0u);

  // An ellipsoid tapers to its tips without a second deepest point: nothing is cut.
  const glm::ivec3 d(80, 40, 40);
  Mask m(std::size_t(d.x) * std::size_t(d.y) * std::size_t(d.z), 0);
  for (int k = 0; k < d.z; ++k)
    for (int j = 0; j < d.y; ++j)
      for (int i = 0; i < d.x; ++i) {
        glm::dvec3 e = (glm::dvec3(i, j, k) - glm::dvec3(40, 20, 20)) / glm::dvec3(36, 15, 12);
        m[(std::size_t(k) * std::size_t(d.y) + std::size_t(j)) * std::size_t(d.x) +
          std::size_t(i)] = glm::dot(e, e) <= 1.0;
      }
  auto depth = levelset::squaredDistanceTo(m, d, glm::dvec3(1.0), 0, 1);
  Mask core(m.size());
  for (std::size_t q = 0; q < m.size(); ++q)
    core[q] = depth[q] > 4.0f;
  EXPECT_EQ(levelset::splitAtNecks(core, depth, d, 0.75), 0u);
}

// An organ and a neighbour of the same intensity that overlap across a contact deeper than the
// opening radius, so the opening keeps them together; the neck split cuts the neighbour off.
struct Touching {
  sg::ref_ptr<ImageVolume> image;
  sg::ref_ptr<LabelVolume> organ, neighbour;
};

Touching touchingPhantom() {
  VolumeGeometry g;
  g.dims = {120, 70, 36};
  g.spacing = {1.5, 1.5, 3.0};
  Touching t{ImageVolume::create(g), LabelVolume::create(g), LabelVolume::create(g)};
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.0f, 12.0f);
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        glm::dvec3 x = glm::dvec3(i, j, k) * g.spacing;
        glm::dvec3 e = (x - glm::dvec3(55, 52, 54)) / glm::dvec3(40, 32, 36);
        bool organ = glm::dot(e, e) <= 1.0;
        bool neighbour = !organ && glm::distance(x, glm::dvec3(108, 52, 54)) <= 20.0;
        t.image->at(i, j, k) = (organ || neighbour ? 100.0f : 0.0f) + noise(rng);
        t.organ->at(i, j, k) = organ;
        t.neighbour->at(i, j, k) = neighbour;
      }
  return t;
}

std::size_t count(const LabelVolume& m) {
  std::size_t n = 0;
  for (auto v : m.voxels)
    n += v != 0;
  return n;
}

std::size_t overlap(const LabelVolume& a, const LabelVolume& b) {
  std::size_t n = 0;
  for (std::size_t q = 0; q < a.voxels.size(); ++q)
    n += a.voxels[q] && b.voxels[q];
  return n;
}

sg::ref_ptr<LabelVolume> segment(const Touching& t, double neckRatio) {
  LevelSetParameters p;
  p.lower = 60;
  p.upper = 140;
  p.seeds = {{24, 35, 18}, {37, 30, 16}, {41, 39, 20}};
  p.neckRatio = neckRatio;
  auto result = segmentThresholdLevelSet(*t.image, p);
  EXPECT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(result));
  if (!std::holds_alternative<sg::ref_ptr<LabelVolume>>(result)) return nullptr;
  return std::get<sg::ref_ptr<LabelVolume>>(result);
}

TEST(NeckSplit, LevelSetLeavesANeighbourTouchingAcrossAShallowContact) {
  Touching t = touchingPhantom();
  const std::size_t neighbour = count(*t.neighbour);
  auto without = segment(t, 0.0);
  ASSERT_TRUE(without);
  EXPECT_GT(overlap(*without, *t.neighbour), neighbour / 2);  // the opening keeps it
  auto with = segment(t, 0.75);
  ASSERT_TRUE(with);
  std::printf("neighbour %zu voxels: %zu without the split, %zu with; organ Dice %.4f\n", neighbour,
              overlap(*without, *t.neighbour), overlap(*with, *t.neighbour),
              hes_test_levelset::dice(*with, *t.organ));
  EXPECT_LT(overlap(*with, *t.neighbour), neighbour / 5);
  EXPECT_GE(hes_test_levelset::dice(*with, *t.organ), 0.95);
}

TEST(NeckSplit, RefusesARatioOutsideZeroToOne) {
  Touching t = touchingPhantom();
  LevelSetParameters p;
  p.lower = 60;
  p.upper = 140;
  p.seeds = {{24, 35, 18}};
  for (double bad : {-0.1, 1.0, 2.0}) {
    p.neckRatio = bad;
    auto result = segmentThresholdLevelSet(*t.image, p);
    ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(result));
    EXPECT_NE(std::get<sg::Diagnostic>(result).format().find("neck ratio must lie in [0, 1)"),
              std::string::npos);
  }
}

// The heart touches the left lobe's tip of chaos-mr-t2spir-1 across a whole 7.7 mm slice; with
// the default ratio the split takes it out of the front, without it the volume is 8.7% too large.
TEST(NeckSplit, ChaosLosesTheHeartBlobWithTheDefaults) {
  std::string error;
  auto c = hes_test_levelset::loadSharedCase(hes_test::sharedData() / "chaos-mr-t2spir-1", error);
  if (!c) GTEST_SKIP() << error;
  const auto run = [&](double ratio, double& change) {
    c->parameters.neckRatio = ratio;
    auto result = segmentThresholdLevelSet(*c->image, c->parameters);
    EXPECT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(result));
    if (!std::holds_alternative<sg::ref_ptr<LabelVolume>>(result)) return 0.0;
    const auto& mask = *std::get<sg::ref_ptr<LabelVolume>>(result);
    change = double(count(mask)) / double(count(*c->truth)) - 1.0;
    return hes_test_levelset::dice(mask, *c->truth);
  };
  double change = 0.0, changeWithout = 0.0;
  const double d = run(LevelSetParameters{}.neckRatio, change);
  const double without = run(0.0, changeWithout);
  std::printf("chaos-mr-t2spir-1: Dice %.4f, volume %+.1f%% (without the split %.4f, %+.1f%%)\n", d,
              100.0 * change, without, 100.0 * changeWithout);
  EXPECT_GE(d, 0.92);
  EXPECT_LT(std::abs(change), 0.05);
  EXPECT_GT(changeWithout, 0.05);
}

}  // namespace
