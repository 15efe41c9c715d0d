#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "sg/nodes/Geometry.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"
#include "sg/state/StateSet.h"
#include "sg/visitors/ComputeBoundsVisitor.h"
#include "sg/visitors/StatisticsVisitor.h"

namespace {

sg::ref_ptr<sg::Geometry> unitQuad() {
  auto g = sg::Geometry::create();
  g->vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  g->primitives.push_back(sg::PrimitiveSet::arrays(sg::PrimitiveMode::Quads, 0, 4));
  g->dirty();
  return g;
}

TEST(ComputeBounds, AppliesTransforms) {
  auto root = sg::Group::create();
  auto t = sg::Transform::create();
  t->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(10, 0, 0)) *
              glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
  t->addChild(unitQuad());
  root->addChild(t);
  root->addChild(unitQuad());
  const sg::BoundingBox b = sg::computeBound(*root);
  ASSERT_TRUE(b.valid());
  EXPECT_DOUBLE_EQ(b.min.x, 0.0);
  EXPECT_DOUBLE_EQ(b.max.x, 12.0);
  EXPECT_DOUBLE_EQ(b.max.y, 2.0);
  EXPECT_DOUBLE_EQ(b.max.z, 0.0);
}

TEST(ComputeBounds, EmptySceneHasInvalidBound) {
  EXPECT_FALSE(sg::computeBound(*sg::Group::create()).valid());
}

TEST(Geometry, BoundFollowsDirty) {
  auto g = unitQuad();
  EXPECT_DOUBLE_EQ(g->bound().max.x, 1.0);
  const auto rev = g->revision();
  g->vertices[1].x = 4.0f;
  g->dirty();
  EXPECT_GT(g->revision(), rev);
  EXPECT_DOUBLE_EQ(g->bound().max.x, 4.0);
}

TEST(Geometry, ValidateFindsBadIndices) {
  auto g = unitQuad();
  EXPECT_EQ(g->validate(), "");
  g->primitives.push_back(sg::PrimitiveSet::elements(sg::PrimitiveMode::Triangles, {0, 1, 9}));
  EXPECT_NE(g->validate().find("vertex 9"), std::string::npos);
}

TEST(Geometry, TriangleCountsForEveryMode) {
  using M = sg::PrimitiveMode;
  EXPECT_EQ(sg::triangleCount(sg::PrimitiveSet::arrays(M::Triangles, 0, 9)), 3u);
  EXPECT_EQ(sg::triangleCount(sg::PrimitiveSet::arrays(M::TriangleStrip, 0, 6)), 4u);
  EXPECT_EQ(sg::triangleCount(sg::PrimitiveSet::arrays(M::TriangleFan, 0, 5)), 3u);
  EXPECT_EQ(sg::triangleCount(sg::PrimitiveSet::arrays(M::Quads, 0, 8)), 4u);
  EXPECT_EQ(sg::triangleCount(sg::PrimitiveSet::arrays(M::QuadStrip, 0, 6)), 4u);
  EXPECT_EQ(sg::triangleCount(sg::PrimitiveSet::arrays(M::Polygon, 0, 5)), 3u);
  EXPECT_EQ(sg::triangleCount(sg::PrimitiveSet::arrays(M::Lines, 0, 6)), 0u);
  for (M mode : {M::Triangles, M::TriangleStrip, M::TriangleFan, M::Quads, M::QuadStrip}) {
    const auto set = sg::PrimitiveSet::arrays(mode, 0, 12);
    std::uint64_t n = 0;
    sg::forEachTriangle(set, [&n](auto, auto, auto) { ++n; });
    EXPECT_EQ(n, sg::triangleCount(set)) << int(mode);
  }
}

TEST(Statistics, CountsNodesVerticesAndTriangles) {
  auto root = sg::Group::create();
  auto haptic = sg::HapticNode::create();
  auto sw = sg::Switch::create();
  sw->addChild(unitQuad(), true);
  sw->addChild(unitQuad(), false);
  haptic->addChild(sw);
  haptic->getOrCreateStateSet().setUniform("roughness", 0.03f);
  root->addChild(haptic);
  const auto all = sg::collectStatistics(*root);
  EXPECT_EQ(all.groups, 1u);
  EXPECT_EQ(all.hapticNodes, 1u);
  EXPECT_EQ(all.switches, 1u);
  EXPECT_EQ(all.geometries, 2u);
  EXPECT_EQ(all.vertices, 8u);
  EXPECT_EQ(all.triangles, 4u);
  EXPECT_EQ(all.stateSets, 1u);

  sg::StatisticsVisitor active(sg::TraversalMode::ActiveChildren);
  root->accept(active);
  EXPECT_EQ(active.statistics.triangles, 2u);
  EXPECT_EQ(active.statistics.summary(),
            "4 vertices, 2 triangles, 1 geometry, 3 groups, 1 haptic node");
}

TEST(StateSet, UniformsAreReplacedByName) {
  auto s = sg::StateSet::create();
  s->setUniform("f", 0.09f);
  s->setUniform("f", 0.5f);
  ASSERT_EQ(s->uniforms.size(), 1u);
  EXPECT_FLOAT_EQ(std::get<float>(s->findUniform("f")->value), 0.5f);
  EXPECT_EQ(s->findUniform("missing"), nullptr);
}

}  // namespace

#include "sg/visitors/GeometryInstances.h"

namespace {

TEST(GeometryInstances, CarryTheAccumulatedMatrixOfEveryOccurrence) {
  auto quad = unitQuad();
  auto root = sg::Group::create();
  auto outer = sg::Transform::create();
  outer->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 0, 0));
  auto inner = sg::Transform::create();
  inner->matrix = glm::scale(glm::dmat4(1.0), glm::dvec3(3.0));
  inner->addChild(quad);
  outer->addChild(inner);
  root->addChild(outer);
  root->addChild(quad);  // shared: appears twice
  const auto instances = sg::collectGeometryInstances(*root);
  ASSERT_EQ(instances.size(), 2u);
  EXPECT_EQ(instances[0].geometry, quad.get());
  const glm::dvec4 p = instances[0].matrix * glm::dvec4(1, 1, 0, 1);
  EXPECT_DOUBLE_EQ(p.x, 4.0);
  EXPECT_DOUBLE_EQ(p.y, 3.0);
  EXPECT_EQ(instances[1].matrix, glm::dmat4(1.0));
}

TEST(GeometryInstances, NormalMatrixKeepsNormalsPerpendicularUnderNonUniformScale) {
  const glm::dmat4 m = glm::scale(glm::dmat4(1.0), glm::dvec3(1, 4, 1));
  const glm::dvec3 tangent = glm::dmat3(m) * glm::dvec3(1, 1, 0);
  const glm::dvec3 normal = sg::normalMatrix(m) * glm::dvec3(1, -1, 0);
  EXPECT_NEAR(glm::dot(tangent, normal), 0.0, 1e-12);
}

}  // namespace
