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

// An organ and a darker neighbour, both inside a generous window, touching across a wide face
// that no opening cuts: only the organ's own statistics tell them apart.
struct Touching {
  sg::ref_ptr<ImageVolume> image;
  sg::ref_ptr<LabelVolume> organ, neighbour;
};

Touching touchingPhantom(float neighbourLevel, const std::string& modality) {
  VolumeGeometry g = grid({100, 70, 30}, {1.5, 1.5, 3.0});
  Touching t{ImageVolume::create(g), LabelVolume::create(g), LabelVolume::create(g)};
  t.image->modality = modality;
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.0f, 6.0f);
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        glm::dvec3 x = glm::dvec3(i, j, k) * g.spacing;
        glm::dvec3 e = (x - glm::dvec3(55, 52, 45)) / glm::dvec3(38, 36, 33);
        bool organ = glm::dot(e, e) <= 1.0;
        // A slab against the organ's right side, as wide as the organ.
        bool neighbour =
            !organ && x.x > 75 && x.x < 135 && std::abs(x.y - 52) < 30 && std::abs(x.z - 45) < 28;
        float v = organ ? 200.0f : neighbour ? neighbourLevel : 20.0f;
        t.image->at(i, j, k) = v + noise(rng);
        t.organ->at(i, j, k) = organ;
        t.neighbour->at(i, j, k) = neighbour;
      }
  return t;
}

LevelSetParameters touchingParameters() {
  LevelSetParameters p;
  p.lower = 100;
  p.upper = 300;
  p.seeds = {{25, 35, 15}, {35, 30, 12}, {40, 40, 18}};
  return p;
}

TEST(ThresholdLevelSet, RefinedWindowStopsAtADarkerNeighbourOnMr) {
  Touching t = touchingPhantom(150.0f, "MR");
  LevelSetReport report;
  auto result = segmentThresholdLevelSet(*t.image, touchingParameters(), &report);
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(result));
  const auto& mask = *std::get<sg::ref_ptr<LabelVolume>>(result);
  const double d = hes_test_levelset::dice(mask, *t.organ);
  std::printf("refined: Dice %.4f, organ median %.1f spread %.1f, lower %.1f\n", d,
              report.organMedian, report.organSpread, report.refinedLower);
  EXPECT_NEAR(report.organMedian, 200.0, 5.0);
  EXPECT_GT(report.refinedLower, 150.0);
  EXPECT_LT(report.refinedLower, 200.0);
  EXPECT_GE(d, 0.95);
  std::size_t neighbour = 0;
  for (auto v : t.neighbour->voxels)
    neighbour += v;
  // The evolution keeps the given window (it takes back the organ's own dark rim), so it enters
  // the neighbour by the few millimetres it can move, no further.
  EXPECT_LT(overlap(mask, *t.neighbour), neighbour / 10);

  // Turned off, the front runs into the neighbour, as a plain threshold level set does.
  LevelSetParameters off = touchingParameters();
  off.refineWindow = WindowRefinement::Off;
  LevelSetReport offReport;
  auto plain = segmentThresholdLevelSet(*t.image, off, &offReport);
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(plain));
  EXPECT_GT(overlap(*std::get<sg::ref_ptr<LabelVolume>>(plain), *t.neighbour), neighbour / 2);
  EXPECT_EQ(offReport.refinedLower, 0.0);
}

TEST(ThresholdLevelSet, CtWindowIsTakenAsGiven) {
  Touching t = touchingPhantom(150.0f, "CT");
  LevelSetReport report;
  auto result = segmentThresholdLevelSet(*t.image, touchingParameters(), &report);
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(result));
  EXPECT_EQ(report.refinedLower, 0.0);
  // Without a modality, values far below zero say Hounsfield units.
  Touching u = touchingPhantom(150.0f, "");
  u.image->at(0, 0, 0) = -1000.0f;
  LevelSetReport unknown;
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(
      segmentThresholdLevelSet(*u.image, touchingParameters(), &unknown)));
  EXPECT_EQ(unknown.refinedLower, 0.0);
  u.image->at(0, 0, 0) = 20.0f;
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(
      segmentThresholdLevelSet(*u.image, touchingParameters(), &unknown)));
  EXPECT_GT(unknown.refinedLower, 150.0);
}

// A noiseless organ has no spread; the floor keeps its rim.
TEST(ThresholdLevelSet, RefinementKeepsANoiselessOrgan) {
  Touching t = touchingPhantom(150.0f, "MR");
  for (std::size_t q = 0; q < t.image->voxels.size(); ++q)
    t.image->voxels[q] = t.organ->voxels[q] ? 200.0f : t.neighbour->voxels[q] ? 150.0f : 20.0f;
  auto result = segmentThresholdLevelSet(*t.image, touchingParameters());
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(result));
  EXPECT_GE(hes_test_levelset::dice(*std::get<sg::ref_ptr<LabelVolume>>(result), *t.organ), 0.95);
}

}  // namespace

namespace {
using namespace hes::pipeline;

TEST(ThresholdLevelSet, ReportsProgressInOrder) {
  Touching t = touchingPhantom(150.0f, "MR");
  LevelSetParameters p = touchingParameters();
  std::vector<double> seen;
  p.progress = [&seen](double f) { seen.push_back(f); };
  LevelSetReport report;
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(
      segmentThresholdLevelSet(*t.image, p, &report)));
  // Smoothing, the initial front, each iteration, the evolution's end.
  ASSERT_EQ(seen.size(), std::size_t(report.iterations) + 3);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GT(seen.front(), 0.0);
  EXPECT_LE(seen.back(), 1.0);
}

}  // namespace
