#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "HapticTestShapes.h"
#include "hes_test/TestEnvironment.h"
#include "sg/haptics/GodObjectProxy.h"
#include "sg/io/Registry.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/Node.h"

using sg::haptics::GodObjectProxy;
using sg::haptics::HapticScene;

namespace {

bool longMode() {
  const char* v = std::getenv("HES_HAPTICS_LONG");
  return v && *v && std::string(v) != "0";
}

// Random tip paths: mostly hand-speed steps (up to 1.5 mm a tick, 1.5 m/s at 1 kHz), now and
// then a jump of several centimetres; the proxy must never end a tick inside the closed mesh.
void expectProxyNeverInside(const HapticScene& scene, int steps, std::uint64_t seed) {
  const glm::dvec3 lo = scene.boundMin(), hi = scene.boundMax();
  const glm::dvec3 centre = (lo + hi) * 0.5, half = (hi - lo) * 0.5 * 1.3;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  GodObjectProxy proxy;
  glm::dvec3 tip = centre + glm::dvec3(0, 0, half.z * 1.5);
  ASSERT_FALSE(scene.contains(tip));
  proxy.reset(tip);
  int contacts = 0;
  for (int i = 0; i < steps; ++i) {
    glm::dvec3 step(u(rng), u(rng), u(rng));
    step *= (i % 97 == 0) ? 40.0 : 1.5 / std::sqrt(3.0);
    tip += step;
    // Keep the walk around the model (reflect at the box).
    for (int k = 0; k < 3; ++k)
      if (std::abs(tip[k] - centre[k]) > half[k])
        tip[k] = centre[k] + (tip[k] > centre[k] ? half[k] : -half[k]) * 0.9;
    const auto& state = proxy.update(scene.bvh(), tip);
    contacts += state.contact;
    ASSERT_FALSE(scene.contains(state.proxy)) << "step " << i << " proxy " << state.proxy.x << " "
                                              << state.proxy.y << " " << state.proxy.z;
    if (state.contact) {
      ASSERT_TRUE(std::isfinite(state.penetration));
      ASSERT_NEAR(glm::length(state.normal), 1.0, 1e-9);
    }
  }
  EXPECT_GT(contacts, steps / 20);  // the walk really pressed into the surface
}

}  // namespace

TEST(GodObjectProxy, FollowsTheTipInFreeSpace) {
  const HapticScene scene = hes_test::hapticScene(hes_test::floorSquare(100.0));
  GodObjectProxy proxy;
  proxy.reset({0, 0, 10});
  const auto& s = proxy.update(scene.bvh(), {3, 4, 5});
  EXPECT_FALSE(s.contact);
  EXPECT_EQ(s.proxy, glm::dvec3(3, 4, 5));
  EXPECT_EQ(s.penetration, 0.0);
}

TEST(GodObjectProxy, StaysOnTheSurfaceAboveTheTip) {
  const HapticScene scene = hes_test::hapticScene(hes_test::floorSquare(100.0));
  GodObjectProxy proxy(1e-4);
  proxy.reset({0, 0, 10});
  const auto& s = proxy.update(scene.bvh(), {2, 3, -4});
  EXPECT_TRUE(s.contact);
  EXPECT_EQ(s.constraints, 1);
  EXPECT_NEAR(s.proxy.x, 2.0, 1e-9);
  EXPECT_NEAR(s.proxy.y, 3.0, 1e-9);
  EXPECT_NEAR(s.proxy.z, 1e-4, 1e-9);
  EXPECT_NEAR(s.penetration, 4.0 + 1e-4, 1e-9);
  EXPECT_NEAR(s.normal.z, 1.0, 1e-12);
  // Sliding along the surface while pressed in, then letting go.
  EXPECT_NEAR(proxy.update(scene.bvh(), {20, 3, -2}).proxy.x, 20.0, 1e-9);
  EXPECT_FALSE(proxy.update(scene.bvh(), {20, 3, 1}).contact);
}

TEST(GodObjectProxy, NoTunnellingThroughASphereInOneTick) {
  const HapticScene scene = hes_test::hapticScene(hes_test::icosphere(50.0, 3));
  GodObjectProxy proxy;
  proxy.reset({0, 0, 100});
  // 140 mm in one tick (140 m/s), to a point deep inside near the far side.
  const auto& s = proxy.update(scene.bvh(), {0, 0, -40});
  EXPECT_TRUE(s.contact);
  // Still over the top, where the tip went in (sliding down the facets' planes, as a god-object
  // does when pressed far past a convex surface's radius), and outside.
  EXPECT_GT(s.proxy.z, 30.0);
  EXPECT_FALSE(scene.contains(s.proxy));
  EXPECT_GT(s.normal.z, 0.9);  // pushed back up, not through
  EXPECT_GT(s.penetration, 85.0);
}

TEST(GodObjectProxy, RestsInAConcaveCornerOnTwoAndThreePlanes) {
  // Floor z = 0, wall x = 0 (facing +x), wall y = 0 (facing +y): the free region x, y, z > 0.
  auto geometry = sg::Geometry::create();
  geometry->vertices = {{0, 0, 0},   {100, 0, 0},   {100, 100, 0}, {0, 100, 0},
                        {0, 0, 100}, {0, 100, 100}, {100, 0, 100}};
  geometry->primitives.push_back(sg::PrimitiveSet::elements(
      sg::PrimitiveMode::Triangles, {0, 1, 2, 0, 2, 3, 0, 3, 5, 0, 5, 4, 0, 4, 6, 0, 6, 1}));
  const HapticScene scene = hes_test::hapticScene(geometry);
  GodObjectProxy proxy(1e-4);
  proxy.reset({10, 50, 10});
  const auto& two = proxy.update(scene.bvh(), {-5, 50, -5});
  EXPECT_TRUE(two.contact);
  EXPECT_EQ(two.constraints, 2);
  EXPECT_NEAR(two.proxy.x, 1e-4, 1e-9);
  EXPECT_NEAR(two.proxy.z, 1e-4, 1e-9);
  EXPECT_NEAR(two.proxy.y, 50.0, 1e-6);
  proxy.reset({10, 10, 10});
  const auto& three = proxy.update(scene.bvh(), {-5, -5, -5});
  EXPECT_EQ(three.constraints, 3);
  EXPECT_NEAR(glm::length(three.proxy - glm::dvec3(1e-4)), 0.0, 1e-8);
  // Pulling away from one wall leaves the other two.
  const auto& back = proxy.update(scene.bvh(), {-5, 20, -5});
  EXPECT_EQ(back.constraints, 2);
  EXPECT_NEAR(back.proxy.y, 20.0, 1e-6);
}

TEST(GodObjectProxy, NeverEndsInsideASphereOverRandomPaths) {
  const HapticScene scene = hes_test::hapticScene(hes_test::icosphere(50.0, 3));
  expectProxyNeverInside(scene, 1'000'000, 11);
}

TEST(GodObjectProxy, NeverEndsInsideTheSampleOrganOverRandomPaths) {
  const auto file = hes_test::sourceDir() / "data" / "sample" / "organ.ply";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
  sg::NodeResult read = sg::Registry::instance().readNode(file);
  if (!read.ok()) GTEST_SKIP() << "no reader for " << file << ": " << read.message();
  auto node = sg::HapticNode::create();
  node->addChild(read.object());
  const HapticScene scene = HapticScene::fromNode(*node);
  ASSERT_GT(scene.triangles().size(), 100u);
  // Scale the steps to the organ: the helper's are in millimetres, as the pipeline's meshes.
  expectProxyNeverInside(scene, 1'000'000, 12);
}

// The real liver surface of the shared data (a segmented liver, some 50,000 triangles, mm).
TEST(GodObjectProxy, NeverEndsInsideTheRealLiverSurfaceOverRandomPaths) {
  const auto file = hes_test::sharedData() / "liver-surface-msml" / "LiverSurface.stl";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
  sg::NodeResult read = sg::Registry::instance().readNode(file);
  ASSERT_TRUE(read.ok()) << read.message();
  auto node = sg::HapticNode::create();
  node->addChild(read.object());
  const HapticScene scene = HapticScene::fromNode(*node);
  ASSERT_GT(scene.triangles().size(), 1000u);
  expectProxyNeverInside(scene, 1'000'000, 14);
}

// HES_HAPTICS_MODEL=liver.osgt: the same on a scene of one's own (its HapticNodes' triangles),
// e.g. the pipeline's 12,000-triangle liver.
TEST(GodObjectProxy, NeverEndsInsideTheModelNamedInTheEnvironment) {
  const char* model = std::getenv("HES_HAPTICS_MODEL");
  if (!model || !*model) GTEST_SKIP() << "HES_HAPTICS_MODEL is not set";
  sg::NodeResult read = sg::Registry::instance().readNode(model);
  ASSERT_TRUE(read.ok()) << read.message();
  const HapticScene scene = HapticScene::fromNode(*read.object());
  ASSERT_FALSE(scene.empty()) << model << " has no HapticNode triangles";
  expectProxyNeverInside(scene, longMode() ? 1'000'000 : 100'000, 13);
}
