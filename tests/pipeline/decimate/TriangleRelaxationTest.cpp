// TriangleRelaxation and SurfaceProjector: a decimated surface relaxed toward equilateral
// triangles keeps its count, closedness and topology, folds nothing, stays on the surface it
// stands for, and its triangles get better (smallest angle, stretch against an equilateral one).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "DecimateTestMeshes.h"
#include "EdgeCollapseDecimation.h"
#include "TestShapes.h"
#include "TriangleRelaxation.h"
#include "hes_test/TestEnvironment.h"
#include "pipeline/mesh/SurfaceProjector.h"

namespace hp = hes::pipeline;
using hes_test::measure;
using Point = hp::TriMesh::Point;

namespace {

const glm::dvec3 kCentre{-40.0 + 24.3, 12.5 + 23.9, 300.0 + 24.1};

sg::ref_ptr<hp::SurfaceMesh> ellipsoid() {
  return hes_test::marchingCubesShape({50, 50, 50}, 1.0, [&](const glm::dvec3& p) {
    const glm::dvec3 d = (p - kCentre) / glm::dvec3(20.0, 14.0, 9.0);
    return glm::dot(d, d) <= 1.0;
  });
}

sg::ref_ptr<hp::SurfaceMesh> torus() {
  return hes_test::marchingCubesShape({50, 50, 30}, 1.0, [&](const glm::dvec3& p) {
    const glm::dvec3 d = p - glm::dvec3(kCentre.x, kCentre.y, 300.0 + 14.6);
    const double ring = std::hypot(d.x, d.y) - 14.0;
    return ring * ring + d.z * d.z <= 36.0;
  });
}

hp::TriMesh decimated(const hp::TriMesh& input, std::size_t target) {
  hp::TriMesh mesh = input;
  hp::DecimationOptions options;
  options.targetTriangles = target;
  auto result = hp::EdgeCollapseDecimation(options).run(mesh);
  if (auto* d = std::get_if<sg::Diagnostic>(&result)) ADD_FAILURE() << d->format();
  return mesh;
}

hp::RelaxationReport relaxOk(hp::TriMesh& mesh, const hp::TriMesh& surface, int rounds = 8) {
  hp::RelaxationOptions options;
  options.rounds = rounds;
  auto result = hp::TriangleRelaxation(options).run(mesh, surface);
  if (auto* d = std::get_if<sg::Diagnostic>(&result)) {
    ADD_FAILURE() << d->format();
    return {};
  }
  return std::get<hp::RelaxationReport>(result);
}

// The larger over the smaller singular value of the map from an equilateral triangle onto
// this one: the texture stretch an equilateral tile gets on it (1 when equilateral).
double equilateralStretch(const Point& a, const Point& b, const Point& c) {
  const Point e1 = b - a, e2 = c - a;
  const double l1 = e1.norm();
  const Point x = e1 / l1;
  const Point y = (e2 - OpenMesh::dot(e2, x) * x).normalized();
  // Triangle in its plane: (0,0), (l1,0), (u,v); tile: (0,0), (1,0), (1/2, sqrt(3)/2).
  const double u = OpenMesh::dot(e2, x), v = OpenMesh::dot(e2, y);
  const double h = std::sqrt(3.0) / 2.0;
  // J maps the tile's edges onto the triangle's: J = [l1 u; 0 v] * inverse([1 1/2; 0 h]).
  const double j00 = l1, j01 = (u - 0.5 * l1) / h, j10 = 0.0, j11 = v / h;
  const double f = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11;
  const double det = std::abs(j00 * j11 - j01 * j10);
  const double disc = std::sqrt(std::max(0.0, f * f - 4.0 * det * det));
  return std::sqrt((f + disc) / std::max(f - disc, 1e-300));
}

double stretchP95(const hp::TriMesh& mesh) {
  std::vector<double> s;
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge_handle(f);
    s.push_back(equilateralStretch(
        mesh.point(mesh.from_vertex_handle(h)), mesh.point(mesh.to_vertex_handle(h)),
        mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)))));
  }
  std::sort(s.begin(), s.end());
  return s[std::min(s.size() - 1, std::size_t(0.95 * double(s.size())))];
}

void expectSound(const hp::TriMesh& mesh, long euler, std::size_t triangles) {
  const auto s = measure(mesh);
  EXPECT_EQ(s.faces, triangles);
  EXPECT_EQ(s.boundaryEdges, 0u);
  EXPECT_EQ(s.nonManifoldVertices, 0u);
  EXPECT_EQ(2 * s.edges, 3 * s.faces);
  EXPECT_EQ(s.euler(), euler);
  EXPECT_EQ(s.degenerateFaces, 0u);
  EXPECT_GT(s.signedVolume, 0.0);
}

}  // namespace

TEST(SurfaceProjector, FindsTheClosestPointAsABruteForceScanDoes) {
  const auto input = torus();
  ASSERT_TRUE(input);
  const auto& mesh = input->mesh;
  hp::SurfaceProjector projector(mesh);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(-30.0, 30.0);
  const Point centre(kCentre.x, kCentre.y, 300.0 + 14.6);
  for (int i = 0; i < 40; ++i) {
    // Near the surface, far inside the hole and well outside the grid's bounds.
    const double scale = i < 30 ? 1.0 : 4.0;
    const Point p = centre + scale * Point(offset(random), offset(random), offset(random) / 3.0);
    double best = std::numeric_limits<double>::infinity();
    for (auto f : mesh.faces()) {
      // Dense sampling of each triangle stands in for an exact distance: within a tenth of mm.
      auto h = mesh.halfedge_handle(f);
      const Point a = mesh.point(mesh.from_vertex_handle(h));
      const Point b = mesh.point(mesh.to_vertex_handle(h));
      const Point c = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
      for (int s = 0; s <= 4; ++s)
        for (int t = 0; s + t <= 4; ++t)
          best = std::min(best, (a + (b - a) * (s / 4.0) + (c - a) * (t / 4.0) - p).norm());
    }
    const auto hit = projector.closest(p);
    EXPECT_LE(hit.distance, best + 1e-9) << i;
    EXPECT_GT(hit.distance, best - 0.5) << i;  // samples are at most ~0.4 mm apart
    EXPECT_NEAR((hit.point - p).norm(), hit.distance, 1e-9);
    EXPECT_NEAR(hit.normal.norm(), 1.0, 1e-9);
  }
}

TEST(Relaxation, EllipsoidKeepsItsCountAndShapeAndGetsBetterTriangles) {
  const auto input = ellipsoid();
  ASSERT_TRUE(input);
  const auto before = measure(input->mesh);
  hp::TriMesh mesh = decimated(input->mesh, 750);
  const double p95Before = stretchP95(mesh);
  const auto decimatedStats = measure(mesh);
  const auto report = relaxOk(mesh, input->mesh);
  SCOPED_TRACE("ellipsoid");
  expectSound(mesh, before.euler(), 750);
  EXPECT_EQ(hes_test::flippedAgainstNearestInput(input->mesh, mesh, 0.0), 0u);
  EXPECT_GT(report.flips, 0u);
  EXPECT_GT(report.minAngleAfter, report.minAngleBefore + 5.0);
  // No flip or move makes a triangle thinner than it was and than 15 degrees.
  EXPECT_GE(report.minAngleAfter, std::min(report.minAngleBefore, 15.0) - 1e-9);
  EXPECT_NEAR(report.minAngleAfter, hp::smallestAngleDegrees(mesh), 1e-9);
  const double p95After = stretchP95(mesh);
  EXPECT_LT(p95After, 0.8 * p95Before);
  EXPECT_LT(p95After, 1.6);
  // Every vertex is on the input surface: no shrinking, unlike Laplacian smoothing.
  EXPECT_LT(report.maxDistance, 1e-6);
  EXPECT_LT(hes_test::meanDistanceToSurface(mesh, input->mesh), 1e-6);
  EXPECT_LT(std::abs(measure(mesh).signedVolume - decimatedStats.signedVolume),
            0.02 * decimatedStats.signedVolume);
  EXPECT_NEAR(report.volumeBefore, decimatedStats.signedVolume, 1e-6 * report.volumeBefore);
  // Edge-length decimation merges at midpoints, inside a convex surface; back on it the volume
  // grows toward the input's.
  EXPECT_GT(report.volumeChangePercent(), 0.0);
  EXPECT_LT(std::abs(report.volumeAfter - before.signedVolume),
            std::abs(report.volumeBefore - before.signedVolume));
  std::printf("ellipsoid 750: min angle %.1f -> %.1f deg, stretch p95 %.2f -> %.2f, %zu flips\n",
              report.minAngleBefore, report.minAngleAfter, p95Before, p95After, report.flips);
}

TEST(Relaxation, TorusKeepsItsHandle) {
  const auto input = torus();
  ASSERT_TRUE(input);
  const auto before = measure(input->mesh);
  hp::TriMesh mesh = decimated(input->mesh, 600);
  const double p95Before = stretchP95(mesh);
  const auto report = relaxOk(mesh, input->mesh);
  expectSound(mesh, before.euler(), 600);
  EXPECT_EQ(before.euler(), 0);
  EXPECT_EQ(hes_test::flippedAgainstNearestInput(input->mesh, mesh, 0.0), 0u);
  EXPECT_GT(report.minAngleAfter, report.minAngleBefore);
  EXPECT_LT(stretchP95(mesh), p95Before);
  EXPECT_LT(report.maxDistance, 1e-6);
}

TEST(Relaxation, ChaosLiverLpmGetsNearlyEquilateralTriangles) {
  const auto file = hes_test::sharedData() / "chaos-mr-t2spir-1/liver_mask.mha";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  const auto input = hes_test::marchingCubesOfMask(file, 1.25);
  ASSERT_TRUE(input);
  const auto before = measure(input->mesh);
  hp::TriMesh mesh = decimated(input->mesh, 750);
  const double p95Before = stretchP95(mesh);
  const auto start = std::chrono::steady_clock::now();
  const auto report = relaxOk(mesh, input->mesh);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  expectSound(mesh, before.euler(), 750);
  // As for the decimation alone (EdgeCollapseDecimationTest): at 15 mm edges a thin flap's two
  // sheets may pass each other, which is not a fold; a fold gives a cosine near -1.
  EXPECT_LE(hes_test::flippedAgainstNearestInput(input->mesh, mesh, -0.5), 2u);
  EXPECT_GT(report.minAngleAfter, report.minAngleBefore);
  EXPECT_GE(report.minAngleAfter, std::min(report.minAngleBefore, 15.0) - 1e-9);
  const double p95After = stretchP95(mesh);
  EXPECT_LT(p95After, 0.8 * p95Before);
  EXPECT_LT(p95After, 2.0);
  EXPECT_LT(report.maxDistance, 1e-6);
  std::printf(
      "chaos 750 (%zu triangles in): min angle %.1f -> %.1f deg, stretch p95 %.2f -> %.2f, %zu "
      "flips, %zu moves refused, volume %+.2f%%, %.1f ms\n",
      before.faces, report.minAngleBefore, report.minAngleAfter, p95Before, p95After, report.flips,
      report.refusedMoves, report.volumeChangePercent(), ms);
}

TEST(Relaxation, ZeroRoundsLeaveTheMeshAsItWas) {
  const auto input = ellipsoid();
  ASSERT_TRUE(input);
  hp::TriMesh mesh = decimated(input->mesh, 400);
  const hp::TriMesh copy = mesh;
  relaxOk(mesh, input->mesh, 0);
  ASSERT_EQ(mesh.n_vertices(), copy.n_vertices());
  for (auto v : mesh.vertices())
    EXPECT_EQ(mesh.point(v), copy.point(v));
}

TEST(Relaxation, RefusesOpenSurfacesEmptyTargetsAndBadOptions) {
  const auto input = ellipsoid();
  ASSERT_TRUE(input);
  hp::TriMesh closed = decimated(input->mesh, 400);
  hp::TriMesh open = closed;
  open.delete_face(*open.faces_begin(), false);
  open.garbage_collection();
  const std::size_t openFaces = open.n_faces();
  const auto message = [](hp::TriMesh& mesh, const hp::TriMesh& surface,
                          hp::RelaxationOptions options) -> std::string {
    auto result = hp::TriangleRelaxation(options).run(mesh, surface);
    if (auto* d = std::get_if<sg::Diagnostic>(&result)) return d->format();
    return "no error";
  };
  EXPECT_NE(message(open, input->mesh, {}).find("closed"), std::string::npos);
  EXPECT_EQ(open.n_faces(), openFaces);
  EXPECT_NE(message(closed, hp::TriMesh(), {}).find("no triangles"), std::string::npos);
  hp::RelaxationOptions bad;
  bad.rounds = -1;
  EXPECT_NE(message(closed, input->mesh, bad).find("rounds"), std::string::npos);
  bad = {};
  bad.step = 0.0;
  EXPECT_NE(message(closed, input->mesh, bad).find("step"), std::string::npos);
  bad = {};
  bad.minNormalCosine = std::nan("");
  EXPECT_NE(message(closed, input->mesh, bad).find("cosine"), std::string::npos);
}
