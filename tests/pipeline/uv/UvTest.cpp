// Texture coordinates on a noisy fine sphere from a coarse one: seamless, undistorted and
// complete under the default method; the paper's method, for contrast, leaves solid colours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "IcoSphere.h"
#include "LowPolyTriangles.h"
#include "TextureCoordinates.h"
#include "UvMetrics.h"
#include "pipeline/texture/TextureTile.h"

namespace hp = hes::pipeline;

namespace {

// HPM: 20,480 triangles of radius 60 mm with 1% radial noise; LPM: 320 triangles, turned so
// that no vertices line up, radius 61 mm so it lies partly inside and partly outside.
struct Spheres {
  hp::TriMesh hpm = hes_test::icoSphere(5, 60.0, 0.01, 7);
  hp::TriMesh lpm = hes_test::icoSphere(2, 61.0, 0.0, 1, hes_test::rotation({0.3, 1.0, 0.2}, 0.7));
};

const Spheres& spheres() {
  static const Spheres s;
  return s;
}

hp::UvReport textured(hp::TriMesh& mesh, const hp::TriMesh& lpm, hp::UvMethod method) {
  hp::UvOptions options;
  options.method = method;
  auto computed = hp::computeTextureCoordinates(mesh, lpm, options);
  EXPECT_TRUE(std::holds_alternative<hp::UvReport>(computed))
      << std::get<sg::Diagnostic>(computed).format();
  return std::holds_alternative<hp::UvReport>(computed) ? std::get<hp::UvReport>(computed)
                                                        : hp::UvReport{};
}

glm::dvec2 uvAt(const hp::TriMesh& mesh, hp::TriMesh::HalfedgeHandle h) {
  const auto& t = mesh.texcoord2D(h);
  return {t[0], t[1]};
}

}  // namespace

// Coarse vertices where other than six triangles meet: there the tiles around the vertex close
// up with a turn of 60 degrees, a symmetry of the pattern, except across the one fine edge where
// a piecewise linear map must take the turn.
std::size_t coneVertices(const hp::TriMesh& lpm) {
  std::size_t cones = 0;
  for (auto v : lpm.vertices())
    cones += lpm.valence(v) != 6;
  return cones;
}

TEST(UvRays, SeamlessUndistortedAndComplete) {
  hp::TriMesh mesh = spheres().hpm;
  auto report = textured(mesh, spheres().lpm, hp::UvMethod::Rays);
  ASSERT_TRUE(mesh.has_halfedge_texcoords2D());
  for (auto h : mesh.halfedges()) {
    if (mesh.is_boundary(h)) continue;
    ASSERT_TRUE(std::isfinite(uvAt(mesh, h).x) && std::isfinite(uvAt(mesh, h).y));
  }
  auto metrics = hp::measureUv(mesh);
  EXPECT_EQ(metrics.triangles, 20480u);
  EXPECT_EQ(metrics.missing, 0u);
  EXPECT_EQ(metrics.degenerate, 0u);
  // The icosahedron's 12 five-valent vertices; elsewhere every fine edge continues the texture.
  ASSERT_EQ(coneVertices(spheres().lpm), 12u);
  EXPECT_LE(metrics.seamDiscontinuities, 12u) << "largest mismatch " << metrics.seamMismatchMax;
  EXPECT_LT(metrics.seamMismatchMax, 0.1);
  EXPECT_LT(metrics.stretchP95, 2.0);
  EXPECT_GE(metrics.stretchMedian, 1.0);
  // The coarse edges are crossed (else the seam check above would have nothing to check).
  EXPECT_GT(report.lpmEdgeCrossings, 1000u);
  EXPECT_GT(metrics.splitEdges, 1000u);
  EXPECT_LT(report.outsideHits, 20u);
  EXPECT_EQ(report.projectedCorners, 0u);
  EXPECT_GT(report.offsetMm, 0.0);
}

TEST(UvRays, ProjectingEveryCornerOntoTheFacesTriangleLeavesSeams) {
  // The literal construction: each corner's own ray against the face's coarse triangle. Across a
  // coarse edge the two sides then disagree by about (height over the LPM) x (fold angle).
  hp::TriMesh mesh = spheres().hpm;
  hp::UvOptions options;
  options.unfoldCorners = false;
  auto computed = hp::computeTextureCoordinates(mesh, spheres().lpm, options);
  ASSERT_TRUE(std::holds_alternative<hp::UvReport>(computed));
  auto metrics = hp::measureUv(mesh);
  EXPECT_EQ(metrics.degenerate, 0u);
  EXPECT_GT(metrics.seamDiscontinuities, metrics.splitEdges / 2);
}

TEST(UvRays, StraddlingTriangleTakesAllCornersFromOneCoarseTriangle) {
  hp::LowPolyTriangles coarse(spheres().lpm);
  for (bool unfold : {false, true}) {
    hp::TriMesh mesh = spheres().hpm;
    hp::UvOptions options;
    options.unfoldCorners = unfold;
    auto computed = hp::computeTextureCoordinates(mesh, spheres().lpm, options);
    ASSERT_TRUE(std::holds_alternative<hp::UvReport>(computed));
    const auto& report = std::get<hp::UvReport>(computed);
    std::size_t straddling = 0, corners = 0, exact = 0;
    double worst = 0.0;
    for (auto f : mesh.faces()) {
      std::int32_t t = report.faceTriangle[std::size_t(f.idx())];
      ASSERT_GE(t, 0);
      // Straddling: some corner's ray against the face's triangle lands outside it.
      bool outside = false;
      for (auto h : mesh.fh_range(f)) {
        const auto& p = mesh.point(mesh.to_vertex_handle(h));
        auto hit = coarse.cast(std::uint32_t(t), {p[0], p[1], p[2]}, report.offsetMm);
        ASSERT_TRUE(hit.ok);
        outside = outside || hit.inside() < 0.0;
        // Recomputed from the one triangle: the same texture coordinates (literal), or the same
        // up to the small difference between the two rays' feet (unfolded); a corner taken from
        // another coarse triangle's tile would be a good part of a tile away.
        glm::dvec2 d =
            hp::TextureTile::toTileSpace(uvAt(mesh, h) - hp::LowPolyTriangles::uvOf(hit));
        worst = std::max(worst, glm::length(d));
        exact += glm::length(d) < 1e-6;
        ++corners;
      }
      straddling += outside;
    }
    EXPECT_GT(straddling, 500u);
    if (unfold) {
      EXPECT_GT(exact, corners * 8 / 10);
    } else {
      EXPECT_EQ(exact, corners);
    }
    EXPECT_LT(worst, 0.1) << (unfold ? "unfolded" : "literal");
  }
}

TEST(UvRays, APointOnACoarseVertexGetsTheTileCorner) {
  hp::LowPolyTriangles coarse(spheres().lpm);
  for (std::uint32_t t = 0; t < coarse.size(); ++t)
    for (int k = 0; k < 3; ++k)
      for (double offset : {0.5, 3.0}) {
        auto hit = coarse.cast(t, coarse.points[coarse.triangles[t][k]], offset);
        ASSERT_TRUE(hit.ok);
        glm::dvec2 uv = hp::LowPolyTriangles::uvOf(hit);
        EXPECT_NEAR(glm::length(uv - hp::TextureTile::kCornersUv[std::size_t(k)]), 0.0, 1e-9);
        EXPECT_NEAR(hit.t, offset, 1e-9);
      }
  // Through the whole method: a fine mesh that is the coarse one gets the corners exactly.
  hp::TriMesh mesh = spheres().lpm;
  textured(mesh, spheres().lpm, hp::UvMethod::Rays);
  for (auto f : mesh.faces()) {
    std::size_t k = 0;
    for (auto h : mesh.fh_range(f)) {
      EXPECT_NEAR(glm::length(uvAt(mesh, h) - hp::TextureTile::kCornersUv[k]), 0.0, 1e-6);
      ++k;
    }
  }
}

TEST(UvPaper, LeavesSolidColoursWhereTheRaysMethodLeavesNone) {
  hp::TriMesh mesh = spheres().hpm;
  auto report = textured(mesh, spheres().lpm, hp::UvMethod::Paper);
  auto metrics = hp::measureUv(mesh);
  EXPECT_EQ(metrics.missing, 0u);
  EXPECT_GT(metrics.degenerate, 0u);
  EXPECT_GT(report.lpmEdgeCrossings, 1000u);
  // Triangles spanning two coarse triangles' frames are badly stretched.
  EXPECT_GT(metrics.stretchMax, 10.0);
}
