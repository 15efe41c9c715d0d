// The real CHAOS liver, decimated to the paper's 12,000 and 750 triangles.
#include <gtest/gtest.h>

#include <cstdio>

#include "LiverMeshes.h"
#include "TextureCoordinates.h"
#include "UvMetrics.h"
#include "hes_test/TestEnvironment.h"

namespace hp = hes::pipeline;

TEST(UvLiver, ChaosLiverIsTexturedWithoutSolidColoursUnlikeThePapersMethod) {
  auto meshes =
      hes_test::liverMeshes(hes_test::sharedData() / "chaos-mr-t2spir-1" / "liver_mask.mha");
  if (!meshes) GTEST_SKIP() << "no CHAOS liver mask in the shared data";
  auto& [hpm, lpm] = *meshes;
  EXPECT_NEAR(double(hpm.n_faces()), 12000.0, 10.0);
  EXPECT_NEAR(double(lpm.n_faces()), 750.0, 10.0);
  std::size_t cones = 0;
  for (auto v : lpm.vertices())
    cones += lpm.valence(v) != 6;

  hp::TriMesh rays = hpm;
  auto computed = hp::computeTextureCoordinates(rays, lpm, {});
  ASSERT_TRUE(std::holds_alternative<hp::UvReport>(computed))
      << std::get<sg::Diagnostic>(computed).format();
  auto metrics = hp::measureUv(rays);
  EXPECT_EQ(metrics.missing, 0u);
  EXPECT_EQ(metrics.degenerate, 0u);
  // The tiles are equilateral, so a coarse triangle's own shape sets the stretch: quadric
  // decimation's long triangles give a p95 of about 6 here (2 needs well-shaped coarse triangles).
  EXPECT_LT(metrics.stretchP95, 8.0);
  EXPECT_LT(metrics.stretchMedian, 3.0);
  // At most one fine edge at each coarse vertex where other than six triangles meet.
  EXPECT_LE(metrics.seamDiscontinuities, cones);

  hp::TriMesh paper = hpm;
  hp::UvOptions options;
  options.method = hp::UvMethod::Paper;
  ASSERT_TRUE(
      std::holds_alternative<hp::UvReport>(hp::computeTextureCoordinates(paper, lpm, options)));
  auto paperMetrics = hp::measureUv(paper);
  EXPECT_GT(paperMetrics.stretchP95, 2.0 * metrics.stretchP95);
  EXPECT_GT(paperMetrics.degenerate, 0u);
}

// Both meshes as hes-pipeline liver decimates them (decimate stage; the LPM relaxed for 8
// rounds): the LPM's nearly equilateral triangles cut the stretch of the HPM's map to a third.
TEST(UvLiver, ChaosLiverOnThePipelinesRelaxedLpmStretchesAThirdAsMuch) {
  const auto mask = hes_test::sharedData() / "chaos-mr-t2spir-1" / "liver_mask.mha";
  auto quadric = hes_test::liverMeshes(mask);
  auto relaxed = hes_test::liverMeshes(mask, 12000, 750, hes_test::LpmPath::Pipeline);
  if (!quadric || !relaxed) GTEST_SKIP() << "no CHAOS liver mask in the shared data";
  EXPECT_EQ(relaxed->second.n_faces(), 750u);
  auto measure = [](std::pair<hp::TriMesh, hp::TriMesh>& meshes) {
    hp::TriMesh hpm = meshes.first;
    auto computed = hp::computeTextureCoordinates(hpm, meshes.second, {});
    EXPECT_TRUE(std::holds_alternative<hp::UvReport>(computed));
    return hp::measureUv(hpm);
  };
  const auto before = measure(*quadric);
  const auto after = measure(*relaxed);
  EXPECT_EQ(after.missing, 0u);
  EXPECT_EQ(after.degenerate, 0u);
  // Issue 4's target is a p95 under 2: the pipeline reaches 1.62 on CHAOS, its HPM smoothed for
  // 25 rounds; here the HPM keeps the terraces of 7.7 mm slices, whose triangles tilt against
  // the LPM's (about 2.05).
  EXPECT_LT(after.stretchP95, 2.5);
  EXPECT_LT(after.stretchMedian, 1.4);
  EXPECT_LT(after.stretchP95, 0.5 * before.stretchP95);
  EXPECT_LT(after.stretchMedian, 0.7 * before.stretchMedian);
  std::printf(
      "uv on the CHAOS LPM: stretch median %.2f p95 %.2f, seams %zu (quadric LPM: %.2f, "
      "%.2f, %zu)\n",
      after.stretchMedian, after.stretchP95, after.seamDiscontinuities, before.stretchMedian,
      before.stretchP95, before.seamDiscontinuities);
}
