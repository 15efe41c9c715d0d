// The p6m folding that the seam metric relies on, and the stretch of a triangle's map.
#include <gtest/gtest.h>

#include <cmath>

#include "TileSymmetry.h"
#include "UvMetrics.h"

namespace hp = hes::pipeline;

namespace {

constexpr double kSqrt3 = 1.7320508075688772;

glm::dvec2 reflect(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  glm::dvec2 d = glm::normalize(b - a);
  glm::dvec2 q = p - a;
  return a + 2.0 * glm::dot(q, d) * d - q;
}

glm::dvec2 rotateAbout(const glm::dvec2& p, const glm::dvec2& c, double angle) {
  glm::dvec2 q = p - c;
  return c + glm::dvec2(std::cos(angle) * q.x - std::sin(angle) * q.y,
                        std::sin(angle) * q.x + std::cos(angle) * q.y);
}

const glm::dvec2 kA(0.0, 0.0), kB(1.0, 0.0), kC(0.5, kSqrt3 / 2.0);
const glm::dvec2 kSamples[] = {{0.1, 0.05}, {0.31, 0.2}, {0.77, 0.1}, {0.45, 0.6}, {-2.3, 4.1}};

}  // namespace

TEST(TileSymmetry, FoldLandsInTheFundamentalTriangle) {
  for (const auto& p : kSamples) {
    glm::dvec2 f = hp::TileSymmetry::fold(p);
    EXPECT_GE(f.y, -1e-12);
    EXPECT_LE(f.x, 0.5 + 1e-12);
    EXPECT_LE(f.y, f.x / kSqrt3 + 1e-12);  // below the 30-degree line from the corner
  }
  // A point already inside stays where it is.
  glm::dvec2 inside(0.3, 0.1);
  EXPECT_NEAR(glm::length(hp::TileSymmetry::fold(inside) - inside), 0.0, 1e-12);
}

TEST(TileSymmetry, FoldIsInvariantUnderTheTilingsSymmetries) {
  for (const auto& p : kSamples) {
    glm::dvec2 f = hp::TileSymmetry::fold(p);
    const glm::dvec2 images[] = {reflect(p, kA, kB),
                                 reflect(p, kB, kC),
                                 reflect(p, kC, kA),               // tile edges
                                 reflect(p, kA, (kB + kC) / 2.0),  // a median
                                 rotateAbout(p, kA, M_PI / 3.0),
                                 rotateAbout(p, kC, M_PI / 3.0),
                                 rotateAbout(p, (kA + kB + kC) / 3.0, 2.0 * M_PI / 3.0),
                                 p + glm::dvec2(1.0, 0.0),
                                 p + glm::dvec2(0.5, kSqrt3 / 2.0),
                                 p + glm::dvec2(0.0, kSqrt3)};
    for (const auto& q : images)
      EXPECT_NEAR(glm::length(hp::TileSymmetry::fold(q) - f), 0.0, 1e-9) << p.x << "," << p.y;
  }
}

TEST(TileSymmetry, DistinctTexelsFoldApart) {
  // Not related by any symmetry: a rotation about the centre by 60 degrees is not one (3-fold).
  glm::dvec2 p(0.3, 0.1), centre = (kA + kB + kC) / 3.0;
  EXPECT_GT(glm::length(hp::TileSymmetry::fold(rotateAbout(p, centre, M_PI / 3.0)) -
                        hp::TileSymmetry::fold(p)),
            0.01);
  EXPECT_GT(glm::length(hp::TileSymmetry::fold({0.2, 0.05}) - hp::TileSymmetry::fold(p)), 0.05);
}

TEST(TileSymmetry, SegmentMismatchSeesMirroredAndShiftedEdges) {
  glm::dvec2 a(0.2, 0.1), b(0.6, 0.3);
  EXPECT_LT(hp::TileSymmetry::segmentMismatch(a, b, reflect(a, kB, kC), reflect(b, kB, kC)), 1e-9);
  EXPECT_LT(hp::TileSymmetry::segmentMismatch(a, b, a + kC, b + kC), 1e-9);
  glm::dvec2 shift(0.05, 0.0);
  EXPECT_GT(hp::TileSymmetry::segmentMismatch(a, b, a + shift, b + shift), 0.01);
  // Ends matching under different symmetries: the texture between them does not continue.
  EXPECT_GT(hp::TileSymmetry::segmentMismatch(a, b, b, a), 0.01);
  EXPECT_TRUE(std::isinf(hp::TileSymmetry::segmentMismatch(a, b, {std::nan(""), 0.0}, b)));
}

TEST(TriangleStretch, IsOneForASimilarityAndTheAspectOfAStretch) {
  glm::dvec3 p0(0, 0, 0), p1(10, 0, 0), p2(5, 10 * kSqrt3 / 2.0, 0);
  EXPECT_NEAR(hp::triangleStretch(p0, p1, p2, kA, kB, kC), 1.0, 1e-9);
  // Any rotation or mirror of the tile is still a similarity.
  EXPECT_NEAR(hp::triangleStretch(p0, p2, p1, kA, kB, kC), 1.0, 1e-9);
  // Doubled along x in tile space.
  EXPECT_NEAR(hp::triangleStretch(p0, p1, p2, kA, 2.0 * kB, glm::dvec2(2.0 * kC.x, kC.y)), 2.0,
              1e-9);
  EXPECT_TRUE(std::isinf(hp::triangleStretch(p0, p1, p2, kA, kB, 0.5 * kB)));
  EXPECT_EQ(hp::triangleStretch(p0, p1, p0, kA, kB, kC), 0.0);
}
