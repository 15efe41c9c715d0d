// The fold into the fundamental domain of p6m and the lobule point set built on it.
#include <gtest/gtest.h>

#include <random>

#include "LobulePoints.h"
#include "TileSymmetry.h"

namespace tx = hes::pipeline::texture;
using TS = tx::TileSymmetry;

TEST(TileSymmetry, FoldLandsInTheDomainAndForgetsTheGroup) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(-5.0, 5.0);
  const auto& group = TS::pointGroup();
  for (int n = 0; n < 5000; ++n) {
    const glm::dvec2 p(any(rng), any(rng));
    const glm::dvec2 f = TS::fold(p);
    ASSERT_TRUE(TS::inDomain(f, 1e-12)) << p.x << "," << p.y;
    for (const glm::dmat2& r : group) {
      const glm::dvec2 g = TS::fold(r * p + 2.0 * TS::kLatticeA - 3.0 * TS::kLatticeB);
      EXPECT_NEAR(glm::distance(f, g), 0.0, 1e-12);
    }
  }
  // A point of the domain is its own fold.
  const glm::dvec2 inside(0.3, 0.1);
  EXPECT_NEAR(glm::distance(TS::fold(inside), inside), 0.0, 1e-15);
}

TEST(TileSymmetry, PointGroupIsOrthogonalWithSixReflections) {
  int reflections = 0;
  for (const glm::dmat2& r : TS::pointGroup()) {
    const glm::dmat2 e = glm::transpose(r) * r;
    EXPECT_NEAR(e[0][0], 1.0, 1e-12);
    EXPECT_NEAR(e[0][1], 0.0, 1e-12);
    EXPECT_NEAR(e[1][1], 1.0, 1e-12);
    if (glm::determinant(r) < 0.0) ++reflections;
  }
  EXPECT_EQ(reflections, 6);
}

TEST(LobulePoints, SitesAreSpacedAndCountedPerPeriod) {
  const double spacing = 0.1;
  tx::LobulePoints points(spacing, 1);
  ASSERT_FALSE(points.sites().empty());
  // No two centres near the domain closer than the Poisson radius.
  const auto& images = points.images();
  double closest = 1e9;
  for (std::size_t a = 0; a < images.size(); ++a)
    for (std::size_t b = a + 1; b < images.size(); ++b)
      closest = std::min(closest, glm::distance(images[a].centre, images[b].centre));
  EXPECT_GE(closest, 0.8 * spacing - 1e-9);
  // About one lobule per hexagon of that spacing: 4 tiles of sqrt(3)/4 over sqrt(3)/2 * s^2.
  const double hexagons = TS::kSqrt3 / (TS::kSqrt3 / 2.0 * spacing * spacing);
  EXPECT_GT(points.lobulesPerPeriod(), 0.6 * hexagons);
  EXPECT_LT(points.lobulesPerPeriod(), 1.3 * hexagons);
  // Some sites sit on mirrors, so lobules straddle tile edges.
  int onMirror = 0;
  for (const auto& s : points.sites())
    if (s.stabilizer > 1) ++onMirror;
  EXPECT_GT(onMirror, 0);
}
