#include <gtest/gtest.h>

#include <chrono>

#include "SharedCase.h"
#include "ThresholdLevelSet.h"
#include "hes_test/TestEnvironment.h"

namespace {
using namespace hes::pipeline;

// Dice of the default-parameter segmentation of a shared case, with its time printed.
double segmentCase(const std::string& name) {
  std::string error;
  auto c = hes_test_levelset::loadSharedCase(hes_test::sharedData() / name, error);
  EXPECT_TRUE(c.has_value()) << error;
  if (!c) return 0.0;
  LevelSetReport report;
  auto start = std::chrono::steady_clock::now();
  auto result = segmentThresholdLevelSet(*c->image, c->parameters, &report);
  double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(std::holds_alternative<sg::ref_ptr<LabelVolume>>(result));
  if (!std::holds_alternative<sg::ref_ptr<LabelVolume>>(result)) return 0.0;
  const auto& mask = *std::get<sg::ref_ptr<LabelVolume>>(result);
  double d = hes_test_levelset::dice(mask, *c->truth);
  std::size_t truth = 0;
  for (auto v : c->truth->voxels)
    truth += v != 0;
  std::printf(
      "%s: Dice %.4f, %.0f ms, %d iterations (rms %.4f), %zu initial, %zu final, %zu truth\n",
      name.c_str(), d, ms, report.iterations, report.lastRmsChange, report.initialVoxels,
      report.finalVoxels, truth);
  for (const auto& w : report.warnings)
    std::printf("  warning: %s\n", w.c_str());
  return d;
}

// Issue 3's target (reached: 0.924; 0.909 without the neck split, 0.865 before the MR window
// refinement, which cuts the darker neighbours the case's window lets in).
TEST(ThresholdLevelSetRealCases, DiceOnChaosAtLeast090) {
  EXPECT_GE(segmentCase("chaos-mr-t2spir-1"), 0.90);
}

// Issue 3's target, reached (0.9145, 0.917 without the neck split; CT windows are not refined).
TEST(ThresholdLevelSetRealCases, DiceOnIrcadAtLeast090) {
  EXPECT_GE(segmentCase("ircadb-ct-1.17"), 0.90);
}

}  // namespace
