// Renders real surfaces: the public liver surface of ../shared/data (skipped when absent).

#include <gtest/gtest.h>

#include "ImageMeasures.h"
#include "OffscreenFixture.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"

namespace {

class RealMesh : public hes_test::OffscreenFixture {};

TEST_F(RealMesh, LiverSurfaceStlFillsTheHomeViewAndIsShaded) {
  const auto file = hes_test::sharedData() / "liver-surface-msml" / "LiverSurface.stl";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not there";
  sg::Registry registry;
  sg::NodeResult read = registry.readNode(file);
  ASSERT_TRUE(read.ok()) << read.message();
  auto image = render(*read.object(), homeCamera(*read.object()));
  keep(*image, "liver_surface_stl");
  const auto m = hes_test::ImageMeasures::of(*image, glm::ivec3(0));
  // The home view fits the bound's sphere; an organ fills a good part of that disc.
  EXPECT_GT(m.coverage, 0.15);
  EXPECT_LT(m.coverage, 0.785);
  EXPECT_NEAR(m.centroid.x, kSize / 2.0, kSize * 0.15);
  EXPECT_NEAR(m.centroid.y, kSize / 2.0, kSize * 0.15);
  EXPECT_GT(m.luminanceStdDev, 15.0) << "lit, not a flat silhouette";
  EXPECT_EQ(renderer->lastFrame().triangles, 49992u);
}

}  // namespace
