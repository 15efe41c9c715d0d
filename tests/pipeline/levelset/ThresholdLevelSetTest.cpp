#include <gtest/gtest.h>

#include <random>

#include "SharedCase.h"
#include "ThresholdLevelSet.h"

namespace {
using namespace hes::pipeline;

VolumeGeometry grid(glm::ivec3 dims, glm::dvec3 spacing) {
  VolumeGeometry g;
  g.dims = dims;
  g.spacing = spacing;
  return g;
}

// An ellipsoid (the organ) and a sphere of the same intensity (a neighbour) joined by a thin
// rod, in noise; the masks of each part come back for scoring.
struct Phantom {
  sg::ref_ptr<ImageVolume> image;
  sg::ref_ptr<LabelVolume> organ, neighbour;
};

// Sizes of an organ and its neighbour that are large against the opening radius, like a liver.
Phantom bridgedPhantom(bool withCavity) {
  VolumeGeometry g = grid({110, 70, 36}, {1.5, 1.5, 3.0});
  Phantom p{ImageVolume::create(g), LabelVolume::create(g), LabelVolume::create(g)};
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 12.0f);
  const glm::dvec3 centre(55, 52, 54), semiAxes(40, 32, 36), cavityCentre(50, 52, 54);
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        glm::dvec3 x = glm::dvec3(i, j, k) * g.spacing;
        glm::dvec3 e = (x - centre) / semiAxes;
        bool organ = glm::dot(e, e) <= 1.0;
        bool neighbour = glm::distance(x, glm::dvec3(125, 52, 54)) <= 18.0;
        bool rod = x.x > 85 && x.x < 115 && glm::length(glm::dvec2(x.y - 52, x.z - 54)) <= 2.0;
        bool cavity = withCavity && glm::distance(x, cavityCentre) <= 7.0;
        float v = (organ || neighbour || rod) && !cavity ? 100.0f : 0.0f;
        p.image->at(i, j, k) = v + noise(rng);
        p.organ->at(i, j, k) = organ;
        p.neighbour->at(i, j, k) = neighbour;
      }
  return p;
}

LevelSetParameters phantomParameters() {
  LevelSetParameters p;
  p.lower = 60;
  p.upper = 140;
  p.seeds = {{24, 35, 18}, {37, 30, 16}, {41, 39, 20}};
  return p;
}

std::size_t overlap(const LabelVolume& a, const LabelVolume& b) {
  std::size_t n = 0;
  for (std::size_t q = 0; q < a.voxels.size(); ++q)
    n += a.voxels[q] && b.voxels[q];
  return n;
}

TEST(ThresholdLevelSet, SegmentsNoisyEllipsoidWithoutLeakingThroughBridge) {
  Phantom ph = bridgedPhantom(false);
  LevelSetReport report;
  auto result = segmentThresholdLevelSet(*ph.image, phantomParameters(), &report);
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(result))
      << std::get<sg::Diagnostic>(result).format();
  const auto& mask = *std::get<sg::ref_ptr<LabelVolume>>(result);
  double d = hes_test_levelset::dice(mask, *ph.organ);
  std::printf("phantom Dice %.4f, %d iterations\n", d, report.iterations);
  EXPECT_GE(d, 0.95);
  EXPECT_EQ(overlap(mask, *ph.neighbour), 0u);
  EXPECT_TRUE(report.warnings.empty());
}

TEST(ThresholdLevelSet, FillsInternalHole) {
  Phantom ph = bridgedPhantom(true);
  auto result = segmentThresholdLevelSet(*ph.image, phantomParameters());
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(result));
  const auto& mask = *std::get<sg::ref_ptr<LabelVolume>>(result);
  EXPECT_EQ(mask.at(33, 35, 18), 1);  // the cavity's centre
  EXPECT_GE(hes_test_levelset::dice(mask, *ph.organ), 0.95);

  LevelSetParameters keep = phantomParameters();
  keep.fillHoles = false;
  auto open = segmentThresholdLevelSet(*ph.image, keep);
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(open));
  EXPECT_EQ(std::get<sg::ref_ptr<LabelVolume>>(open)->at(33, 35, 18), 0);
}

std::string errorOf(const ImageVolume& image, const LevelSetParameters& p) {
  auto result = segmentThresholdLevelSet(image, p);
  if (!std::holds_alternative<sg::Diagnostic>(result)) return "";
  return std::get<sg::Diagnostic>(result).format();
}

TEST(ThresholdLevelSet, RefusesBadSeedsAndWindow) {
  Phantom ph = bridgedPhantom(false);
  LevelSetParameters p = phantomParameters();
  p.seeds[1] = {110, 10, 10};
  EXPECT_NE(errorOf(*ph.image, p).find("seed (110, 10, 10) lies outside the volume"),
            std::string::npos);
  p = phantomParameters();
  p.seeds[2] = {-1, 0, 0};
  EXPECT_NE(errorOf(*ph.image, p).find("outside the volume"), std::string::npos);
  p = phantomParameters();
  p.lower = p.upper;
  EXPECT_NE(errorOf(*ph.image, p).find("lower threshold must be below"), std::string::npos);
  p = phantomParameters();
  p.seeds.clear();
  EXPECT_NE(errorOf(*ph.image, p).find("no seed"), std::string::npos);
  p = phantomParameters();
  p.seeds = {{2, 2, 2}, {3, 3, 3}, {4, 4, 4}};  // all in the background
  EXPECT_NE(errorOf(*ph.image, p).find("every seed lies outside the intensity window"),
            std::string::npos);
}

TEST(ThresholdLevelSet, WarnsAboutOneSeedOutsideWindow) {
  Phantom ph = bridgedPhantom(false);
  LevelSetParameters p = phantomParameters();
  p.seeds[2] = {2, 2, 2};
  LevelSetReport report;
  auto result = segmentThresholdLevelSet(*ph.image, p, &report);
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(result));
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("seed (2, 2, 2)"), std::string::npos);
  // The background seed's sphere shrinks away; the organ is still found.
  const auto& mask = *std::get<sg::ref_ptr<LabelVolume>>(result);
  EXPECT_GE(hes_test_levelset::dice(mask, *ph.organ), 0.95);
  EXPECT_EQ(mask.at(2, 2, 2), 0);
}

}  // namespace
