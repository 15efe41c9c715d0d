#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <numbers>
#include <vector>

#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Switch.h"
#include "sg/nodes/Transform.h"
#include "sg/visitors/SmoothingVisitor.h"

namespace {

using sg::PrimitiveMode;
using sg::PrimitiveSet;

constexpr double kPi = std::numbers::pi;

double degrees(double d) {
  return d * kPi / 180.0;
}

// A unit cube: 8 shared corners, 12 outward-facing triangles.
sg::ref_ptr<sg::Geometry> cube() {
  auto g = sg::Geometry::create();
  g->vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  g->primitives.push_back(PrimitiveSet::elements(
      PrimitiveMode::Triangles, {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7}));
  return g;
}

// A flat n x n grid of quads in the z = 0 plane.
sg::ref_ptr<sg::Geometry> plane(int n) {
  auto g = sg::Geometry::create();
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x)
      g->vertices.push_back({float(x), float(y), 0.0f});
  std::vector<std::uint32_t> quads;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const std::uint32_t i = std::uint32_t(y * (n + 1) + x);
      quads.insert(quads.end(), {i, i + 1, i + std::uint32_t(n) + 2, i + std::uint32_t(n) + 1});
    }
  g->primitives.push_back(PrimitiveSet::elements(PrimitiveMode::Quads, quads));
  return g;
}

// An n-sided prism around z without caps: neighbouring side faces meet at 360/n degrees.
sg::ref_ptr<sg::Geometry> prismSides(int n) {
  auto g = sg::Geometry::create();
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    g->vertices.push_back({float(std::cos(a)), float(std::sin(a)), 0.0f});
    g->vertices.push_back({float(std::cos(a)), float(std::sin(a)), 1.0f});
  }
  std::vector<std::uint32_t> indices;
  for (int i = 0; i < n; ++i) {
    const std::uint32_t b0 = std::uint32_t(2 * i), t0 = b0 + 1;
    const std::uint32_t b1 = std::uint32_t(2 * ((i + 1) % n)), t1 = b1 + 1;
    indices.insert(indices.end(), {b0, b1, t1, b0, t1, t0});
  }
  g->primitives.push_back(PrimitiveSet::elements(PrimitiveMode::Triangles, indices));
  return g;
}

glm::vec3 faceNormal(const sg::Geometry& g, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  return glm::normalize(glm::cross(g.vertices[b] - g.vertices[a], g.vertices[c] - g.vertices[a]));
}

void expectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-6f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(SmoothingVisitor, FlatPlaneHasUnitNormalsAlongItsAxis) {
  for (double angle : {kPi, degrees(30)}) {
    auto g = plane(4);
    sg::smooth(*g, angle);
    ASSERT_EQ(g->normals.size(), g->vertices.size());
    EXPECT_EQ(g->normalBinding, sg::Binding::PerVertex);
    EXPECT_EQ(g->validate(), "");
    for (const auto& n : g->normals)
      expectNear(n, {0, 0, 1});
  }
}

TEST(SmoothingVisitor, CubeAtPiWeldsAreaWeightedFaceNormals) {
  auto g = cube();
  sg::smooth(*g);
  ASSERT_EQ(g->vertices.size(), 8u);
  ASSERT_EQ(g->normals.size(), 8u);
  // Corner 0 has two triangles of face z=0, two of y=0 and one of x=0: the cross products are
  // weighted by area, so its normal is (-1, -2, -2) normalised, not the diagonal.
  expectNear(g->normals[0], glm::normalize(glm::vec3(-1, -2, -2)));
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(glm::length(g->normals[i]), 1.0f, 1e-6f);
    const glm::vec3 outward = g->vertices[i] - glm::vec3(0.5f);
    for (int k = 0; k < 3; ++k)
      EXPECT_GT(g->normals[i][k] * outward[k], 0.0f) << "vertex " << i << " axis " << k;
  }
  // Only the normals change at pi.
  EXPECT_EQ(g->primitives[0].indices.size(), 36u);
}

TEST(SmoothingVisitor, WeldsCopiesAtExactlyTheSamePosition) {
  // Two triangles folded along the edge x = 0 with separate vertices there; a third vertex sits
  // one float step away and must not be welded.
  auto g = sg::Geometry::create();
  const float nudged = std::nextafter(1.0f, 2.0f);
  g->vertices = {{0, 0, 0},  {0, 1, 0}, {1, 0, 1},      {0, 0, 0},
                 {-1, 0, 1}, {0, 1, 0}, {0, nudged, 0}, {-0.0f, 0, 0}};
  g->primitives.push_back(PrimitiveSet::arrays(PrimitiveMode::Triangles, 0, 6));
  sg::smooth(*g);
  const glm::vec3 welded =
      glm::normalize(glm::cross(g->vertices[1] - g->vertices[0], g->vertices[2] - g->vertices[0]) +
                     glm::cross(g->vertices[4] - g->vertices[3], g->vertices[5] - g->vertices[3]));
  for (std::size_t i : {0u, 1u, 3u, 5u})
    expectNear(g->normals[i], welded);
  // Unused vertices share the normal of their position (-0 equals +0) or have none.
  expectNear(g->normals[7], welded);
  expectNear(g->normals[6], {0, 0, 0});
  expectNear(g->normals[2], faceNormal(*g, 0, 1, 2));
}

TEST(SmoothingVisitor, CubeAtHalfPiSplitsEveryCornerIntoOneCopyPerFace) {
  auto g = cube();
  sg::smooth(*g, kPi / 2);
  // Every corner touches 3 faces and more than 2 triangles: 3 copies appended each, and the
  // original is left unused with a zero normal (as osgUtil does).
  ASSERT_EQ(g->vertices.size(), 32u);
  ASSERT_EQ(g->normals.size(), 32u);
  EXPECT_EQ(g->validate(), "");
  for (std::size_t i = 0; i < 8; ++i)
    expectNear(g->normals[i], {0, 0, 0});
  ASSERT_EQ(g->primitives.size(), 1u);
  const auto& indices = g->primitives[0].indices;
  ASSERT_EQ(indices.size(), 36u);
  for (std::size_t t = 0; t < 12; ++t) {
    const glm::vec3 face = faceNormal(*g, indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_GE(indices[3 * t + k], 8u);
      expectNear(g->normals[indices[3 * t + k]], face);
    }
  }
}

TEST(SmoothingVisitor, CreaseAngleDecidesWhichPrismEdgesStaySmooth) {
  // Side faces of a hexagonal prism meet at 60 degrees. Each ring vertex has two triangles of one
  // face and one of the other, so its normal lies 20 and 40 degrees from the two faces.
  auto smooth = prismSides(6);
  sg::smooth(*smooth, degrees(100));
  EXPECT_EQ(smooth->vertices.size(), 12u);
  for (std::size_t i = 0; i < smooth->vertices.size(); ++i) {
    const glm::vec3 p = smooth->vertices[i];
    const glm::vec3 radial = glm::normalize(glm::vec3(p.x, p.y, 0));
    EXPECT_NEAR(glm::length(smooth->normals[i]), 1.0f, 1e-6f);
    EXPECT_NEAR(smooth->normals[i].z, 0.0f, 1e-6f);
    EXPECT_GT(glm::dot(smooth->normals[i], radial), std::cos(degrees(20.5)));
  }

  auto sharp = prismSides(6);
  sg::smooth(*sharp, degrees(30));
  // Every ring vertex splits into one copy per face; the originals stay unused.
  EXPECT_EQ(sharp->vertices.size(), 12u + 24u);
  const auto& indices = sharp->primitives[0].indices;
  for (std::size_t t = 0; t * 3 < indices.size(); ++t) {
    const glm::vec3 face =
        faceNormal(*sharp, indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]);
    for (std::size_t k = 0; k < 3; ++k)
      expectNear(sharp->normals[indices[3 * t + k]], face, 1e-6f);
  }
}

TEST(SmoothingVisitor, SplitCopiesEveryPerVertexArray) {
  auto g = cube();
  for (std::size_t i = 0; i < 8; ++i) {
    g->colors.push_back({float(i), 0.5f, 0.25f, 1.0f});
    g->tangents.push_back({0.0f, float(i), 0.0f, 1.0f});
  }
  g->texCoords.resize(2);
  for (std::size_t i = 0; i < 8; ++i) {
    g->texCoords[0].push_back({float(i), -float(i)});
    g->texCoords[1].push_back({float(i) * 2.0f, 1.0f});
  }
  const auto original = g->vertices;
  sg::smooth(*g, kPi / 2);
  ASSERT_EQ(g->vertices.size(), 32u);
  EXPECT_EQ(g->validate(), "");
  ASSERT_EQ(g->colors.size(), 32u);
  ASSERT_EQ(g->tangents.size(), 32u);
  ASSERT_EQ(g->texCoords[0].size(), 32u);
  ASSERT_EQ(g->texCoords[1].size(), 32u);
  for (std::size_t i = 8; i < 32; ++i) {
    // The source of a copy is the original corner at the same position.
    std::size_t source = 8;
    for (std::size_t j = 0; j < 8; ++j)
      if (original[j] == g->vertices[i]) source = j;
    ASSERT_LT(source, 8u) << i;
    EXPECT_EQ(g->colors[i].x, float(source));
    EXPECT_EQ(g->tangents[i].y, float(source));
    EXPECT_EQ(g->texCoords[0][i], glm::vec2(float(source), -float(source)));
    EXPECT_EQ(g->texCoords[1][i].x, float(source) * 2.0f);
  }
}

TEST(SmoothingVisitor, OverallColourIsNotCopied) {
  auto g = cube();
  g->colors = {{1, 0, 0, 1}};
  g->colorBinding = sg::Binding::Overall;
  sg::smooth(*g, kPi / 2);
  EXPECT_EQ(g->colors.size(), 1u);
  EXPECT_EQ(g->validate(), "");
}

TEST(SmoothingVisitor, TwoTrianglesAtAFoldGetOneCopy) {
  // A fold of 90 degrees along the shared edge 0-1: the corners of that edge are problems with
  // exactly two triangles, so the second triangle gets one copy of each and the first keeps the
  // originals.
  auto g = sg::Geometry::create();
  g->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  g->primitives.push_back(PrimitiveSet::elements(PrimitiveMode::Triangles, {0, 1, 2, 1, 0, 3}));
  sg::smooth(*g, degrees(45));
  ASSERT_EQ(g->vertices.size(), 6u);
  EXPECT_EQ(g->primitives[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 5, 4, 3}));
  EXPECT_EQ(g->vertices[4], g->vertices[0]);
  EXPECT_EQ(g->vertices[5], g->vertices[1]);
  expectNear(g->normals[0], {0, 0, 1});
  expectNear(g->normals[4], {0, 1, 0});
}

TEST(SmoothingVisitor, StripsFansAndQuadsMatchTheirTriangleLists) {
  // The same curved surface as a strip, a fan, quads and as the triangles they rasterise to.
  const std::vector<glm::vec3> ring = {{0, 0, 0},    {1, 0, 0.2f}, {0, 1, 0.1f},
                                       {1, 1, 0.5f}, {0, 2, 0.4f}, {1, 2, 0.9f}};
  const std::vector<std::pair<PrimitiveSet, std::vector<std::uint32_t>>> cases = {
      {PrimitiveSet::arrays(PrimitiveMode::TriangleStrip, 0, 6),
       {0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4}},
      {PrimitiveSet::elements(PrimitiveMode::TriangleFan, {0, 1, 3, 5, 4}),
       {0, 1, 3, 0, 3, 5, 0, 5, 4}},
      {PrimitiveSet::elements(PrimitiveMode::Quads, {0, 1, 3, 2, 2, 3, 5, 4}),
       {0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4}},
      {PrimitiveSet::arrays(PrimitiveMode::QuadStrip, 0, 6), {0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4}},
      {PrimitiveSet::elements(PrimitiveMode::Polygon, {0, 1, 3, 5, 4}),
       {0, 1, 3, 0, 3, 5, 0, 5, 4}},
  };
  for (const auto& [set, triangles] : cases) {
    for (double angle : {kPi, degrees(10)}) {
      auto a = sg::Geometry::create();
      a->vertices = ring;
      a->primitives.push_back(set);
      auto b = sg::Geometry::create();
      b->vertices = ring;
      b->primitives.push_back(PrimitiveSet::elements(PrimitiveMode::Triangles, triangles));
      sg::smooth(*a, angle);
      sg::smooth(*b, angle);
      ASSERT_EQ(a->vertices.size(), b->vertices.size()) << int(set.mode);
      for (std::size_t i = 0; i < a->normals.size(); ++i)
        EXPECT_EQ(a->normals[i], b->normals[i]) << int(set.mode) << " vertex " << i;
      if (angle != kPi) {
        // Splitting rewrites every set with triangles as a triangle list.
        EXPECT_EQ(a->primitives[0].mode, PrimitiveMode::Triangles);
        EXPECT_EQ(a->primitives[0].indices, b->primitives[0].indices);
      }
    }
  }
}

TEST(SmoothingVisitor, DegenerateTrianglesAddNothingAndLeaveNoNaN) {
  auto g = sg::Geometry::create();
  g->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  // A real triangle, a zero-area one (collinear 0, 1, 3) and one repeating an index.
  g->primitives.push_back(
      PrimitiveSet::elements(PrimitiveMode::Triangles, {0, 1, 2, 0, 1, 3, 2, 2, 1}));
  sg::smooth(*g);
  expectNear(g->normals[0], {0, 0, 1});
  expectNear(g->normals[1], {0, 0, 1});
  expectNear(g->normals[3], {0, 0, 0});
  for (double angle : {kPi / 2, degrees(10)}) {
    auto h = sg::Geometry::create();
    h->vertices = g->vertices;
    h->primitives = g->primitives;
    sg::smooth(*h, angle);
    EXPECT_EQ(h->validate(), "");
    for (const auto& n : h->normals)
      EXPECT_FALSE(std::isnan(n.x) || std::isnan(n.y) || std::isnan(n.z));
    // The repeated-index triangle is dropped from the rebuilt list, as osgUtil does.
    EXPECT_EQ(h->primitives[0].indices.size(), 6u);
  }
}

TEST(SmoothingVisitor, GeometryWithoutSurfaceKeepsItsNormalsAtPi) {
  auto g = sg::Geometry::create();
  g->vertices = {{0, 0, 0}, {1, 0, 0}};
  g->normals = {{0, 1, 0}, {0, 1, 0}};
  g->primitives.push_back(PrimitiveSet::arrays(PrimitiveMode::Lines, 0, 2));
  sg::smooth(*g);
  EXPECT_EQ(g->normals[0], glm::vec3(0, 1, 0));
  EXPECT_EQ(g->primitives[0].mode, PrimitiveMode::Lines);
}

TEST(SmoothingVisitor, IndicesPastTheArrayAreIgnored) {
  for (double angle : {kPi, degrees(30)}) {
    auto g = sg::Geometry::create();
    g->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    g->primitives.push_back(
        PrimitiveSet::elements(PrimitiveMode::Triangles, {0, 1, 2, 0, 1, 7, 4000000000u, 1, 2}));
    g->primitives.push_back(PrimitiveSet::arrays(PrimitiveMode::TriangleStrip, 1, 100));
    sg::smooth(*g, angle);
    ASSERT_EQ(g->normals.size(), g->vertices.size());
    expectNear(g->normals[0], {0, 0, 1});
  }
}

TEST(SmoothingVisitor, VisitorReachesGeometryUnderTransformsAndSwitches) {
  auto root = sg::Group::create();
  auto transform = sg::Transform::create();
  auto sw = sg::Switch::create();
  auto under = cube();
  auto off = cube();
  auto top = cube();
  sw->addChild(under, true);
  sw->addChild(off, false);  // osgUtil's visitor traverses all children
  transform->addChild(sw);
  root->addChild(transform);
  root->addChild(top);
  sg::SmoothingVisitor visitor(kPi / 2);
  root->accept(visitor);
  for (const auto& g : {under, off, top}) {
    EXPECT_EQ(g->vertices.size(), 32u);
    EXPECT_EQ(g->normals.size(), 32u);
  }
}

TEST(SmoothingVisitor, BumpsTheRevision) {
  auto g = cube();
  const auto before = g->revision();
  sg::smooth(*g);
  EXPECT_GT(g->revision(), before);
}

}  // namespace
