#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "HapticTestShapes.h"
#include "sg/haptics/HapticScene.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/TissuePresets.h"
#include "sg/nodes/Transform.h"

using sg::haptics::HapticScene;

namespace {

glm::dvec3 randomPoint(std::mt19937_64& rng, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  return {u(rng), u(rng), u(rng)};
}

}  // namespace

TEST(TriangleBvh, ClosestPointMatchesBruteForce) {
  const HapticScene scene = hes_test::hapticScene(hes_test::icosphere(50.0, 3));
  ASSERT_EQ(scene.triangles().size(), 1280u);
  std::mt19937_64 rng(1);
  int found = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 p = randomPoint(rng, 80.0);
    const double radius = i % 2 ? 20.0 : 1e9;
    const auto a = scene.bvh().closestPoint(p, radius);
    const auto b = scene.bvh().closestPointBruteForce(p, radius);
    ASSERT_EQ(a.found, b.found) << i;
    if (!a.found) continue;
    ++found;
    EXPECT_NEAR(a.distance, b.distance, 1e-9);
    EXPECT_NEAR(glm::length(a.point - p), a.distance, 1e-9);
    // On the sphere's facets: within the chord sag of the radius.
    EXPECT_NEAR(glm::length(a.point), 50.0, 0.6);
  }
  EXPECT_GT(found, 1000);
}

TEST(TriangleBvh, FirstHitMatchesBruteForce) {
  const HapticScene scene = hes_test::hapticScene(hes_test::icosphere(50.0, 3));
  std::mt19937_64 rng(2);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 a = randomPoint(rng, 80.0), b = randomPoint(rng, 80.0);
    const auto x = scene.bvh().firstHit(a, b);
    const auto y = scene.bvh().firstHitBruteForce(a, b);
    ASSERT_EQ(x.hit, y.hit) << i;
    if (!x.hit) continue;
    ++hits;
    EXPECT_NEAR(x.t, y.t, 1e-12);
    EXPECT_NEAR(glm::length(x.point), 50.0, 0.6);
  }
  EXPECT_GT(hits, 500);
}

TEST(TriangleBvh, SegmentThroughAnEdgeOrVertexStillHits) {
  const HapticScene scene = hes_test::hapticScene(hes_test::icosphere(50.0, 1));
  // Every vertex and edge midpoint of the mesh, aimed at from outside through the centre.
  for (const auto& t : scene.triangles()) {
    for (const glm::dvec3& target : {t.a, (t.a + t.b) * 0.5}) {
      const auto hit = scene.bvh().firstHit(target * 1.5, glm::dvec3(0.0));
      ASSERT_TRUE(hit.hit);
      EXPECT_NEAR(glm::length(hit.point - target), 0.0, 1e-6);
    }
  }
}

TEST(TriangleBvh, ContainsByRayParity) {
  const HapticScene scene = hes_test::hapticScene(hes_test::icosphere(50.0, 3));
  EXPECT_TRUE(scene.contains({0, 0, 0}));
  EXPECT_TRUE(scene.contains({0, 30, 30}));
  EXPECT_FALSE(scene.contains({0, 0, 51}));
  EXPECT_FALSE(scene.contains({100, 0, 0}));
  std::mt19937_64 rng(3);
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 p = randomPoint(rng, 70.0);
    const double r = glm::length(p);
    if (r < 49.0) {
      EXPECT_TRUE(scene.contains(p)) << r;  // inside the inscribed facets
    }
    if (r > 50.0) {
      EXPECT_FALSE(scene.contains(p)) << r;
    }
  }
}

TEST(TriangleBvh, EmptyTreeAnswersNothing) {
  const sg::haptics::TriangleBvh empty;
  EXPECT_FALSE(empty.closestPoint({0, 0, 0}, 1e9).found);
  EXPECT_FALSE(empty.firstHit({0, 0, 0}, {1, 1, 1}).hit);
  EXPECT_EQ(empty.countCrossings({0, 0, 0}, {1, 0, 0}), 0u);
}

TEST(HapticScene, CollectsOnlyHapticGeometryInWorldCoordinates) {
  auto root = sg::Group::create();
  root->addChild(hes_test::floorSquare(1.0));  // not under a HapticNode: not touched
  auto move = sg::Transform::create();
  move->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(10, 0, 0)) *
                 glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
  auto soft = sg::HapticNode::create();
  soft->material.youngsModulusKPa = 5.0;
  auto hard = sg::HapticNode::create();
  hard->material.youngsModulusKPa = 25.0;
  soft->addChild(hes_test::floorSquare(1.0));
  hard->addChild(hes_test::icosphere(1.0, 0));
  soft->addChild(hard);  // nested: the inner material wins
  move->addChild(soft);
  root->addChild(move);

  const HapticScene scene = HapticScene::fromNode(*root);
  EXPECT_EQ(scene.hapticNodeCount(), 2u);
  ASSERT_EQ(scene.triangles().size(), 2u + 20u);
  int soft5 = 0, hard25 = 0;
  for (std::uint32_t i = 0; i < scene.triangles().size(); ++i) {
    const auto& t = scene.triangles()[i];
    for (const glm::dvec3& p : {t.a, t.b, t.c}) {
      EXPECT_GE(p.x, 10.0 - 2.0 - 1e-9);  // moved and scaled
      EXPECT_LE(p.x, 10.0 + 2.0 + 1e-9);
    }
    const double e = scene.materialOf(i).youngsModulusKPa;
    soft5 += e == 5.0;
    hard25 += e == 25.0;
  }
  EXPECT_EQ(soft5, 2);
  EXPECT_EQ(hard25, 20);
  EXPECT_EQ(scene.boundMin().x, 8.0);
  EXPECT_EQ(scene.boundMax().x, 12.0);
}

TEST(HapticScene, SceneWithoutHapticNodeIsEmpty) {
  auto root = sg::Group::create();
  root->addChild(hes_test::icosphere(1.0, 1));
  const HapticScene scene = HapticScene::fromNode(*root);
  EXPECT_EQ(scene.hapticNodeCount(), 0u);
  EXPECT_TRUE(scene.empty());
}

TEST(HapticScene, SkipsDegenerateAndOutOfRangeTriangles) {
  auto geometry = sg::Geometry::create();
  geometry->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  geometry->primitives.push_back(sg::PrimitiveSet::elements(
      sg::PrimitiveMode::Triangles, {0, 1, 2, 0, 1, 3, 0, 1, 99}));  // good, collinear, bad index
  const HapticScene scene = hes_test::hapticScene(geometry);
  EXPECT_EQ(scene.triangles().size(), 1u);
}

TEST(HapticScene, WithMaterialReplacesEveryMaterial) {
  const HapticScene scene = hes_test::hapticScene(hes_test::icosphere(1.0, 1));
  const HapticScene hard = scene.withMaterial(sg::tissueMaterial(13.0));
  EXPECT_EQ(hard.triangles().size(), scene.triangles().size());
  for (std::uint32_t i = 0; i < hard.triangles().size(); ++i)
    EXPECT_EQ(hard.materialOf(i).youngsModulusKPa, 13.0);
}
