// Laplacian and Taubin smoothing with Delaunay flips: triangle quality, roundness, volume,
// topology, and robustness against degenerate triangles and bad options.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "MeshSmoothing.h"
#include "SmoothTestMeshes.h"
#include "TestShapes.h"

namespace hp = hes::pipeline;
namespace hs = hes::pipeline::smooth;

namespace {

hp::SmoothingReport smooth(hp::TriMesh& mesh, const hp::SmoothingOptions& options) {
  auto result = hp::MeshSmoothing(options).run(mesh);
  if (auto* d = std::get_if<sg::Diagnostic>(&result)) {
    ADD_FAILURE() << d->format();
    return {};
  }
  return std::get<hp::SmoothingReport>(result);
}

void expectSameTopology(const hes_test::MeshStats& before, const hes_test::MeshStats& after) {
  EXPECT_EQ(after.vertices, before.vertices);
  EXPECT_EQ(after.edges, before.edges);
  EXPECT_EQ(after.faces, before.faces);
  EXPECT_EQ(after.boundaryEdges, 0u);
  EXPECT_EQ(after.nonManifoldVertices, 0u);
  EXPECT_EQ(after.euler(), before.euler());
  EXPECT_EQ(after.degenerateFaces, 0u);
  EXPECT_GT(after.signedVolume, 0.0) << "still facing outward";
}

hp::SmoothingOptions withWeights(hs::LaplacianWeights w, hp::SmoothingMethod m) {
  hp::SmoothingOptions o;
  o.weights = w;
  o.method = m;
  return o;
}

}  // namespace

TEST(MeshSmoothing, ImprovesTheTrianglesOfAMarchingCubesSphere) {
  // Blurred first, marching cubes puts vertices anywhere along the cube edges: slivers.
  auto sphere = hes_test::marchingCubesSphere(12.0, 1.0);
  ASSERT_TRUE(sphere);
  const auto r = smooth(sphere->mesh, {});
  EXPECT_EQ(r.rounds, 25);
  EXPECT_GT(r.flips, 0u);
  EXPECT_LT(r.before.minAngleDeg, 1.0);
  EXPECT_GT(r.after.minAngleDeg, 20.0) << r.before.minAngleDeg << " -> " << r.after.minAngleDeg;
  EXPECT_GT(r.after.meanMinAngleDeg, r.before.meanMinAngleDeg + 10.0)
      << r.before.meanMinAngleDeg << " -> " << r.after.meanMinAngleDeg;
  // The figures are the mesh's own.
  EXPECT_NEAR(r.after.volumeMm3, hes_test::measure(sphere->mesh).signedVolume,
              1e-6 * r.after.volumeMm3);

  // On the binary mask's terraces (edge midpoints, no slivers: every angle 30 degrees or more)
  // the mean still rises; the smallest angle may give a little where the terraces round off.
  auto terraced = hes_test::marchingCubesSphere(12.0, 0.0);
  ASSERT_TRUE(terraced);
  const auto t = smooth(terraced->mesh, {});
  EXPECT_GT(t.after.meanMinAngleDeg, t.before.meanMinAngleDeg + 5.0);
  EXPECT_GT(t.after.minAngleDeg, 20.0);
  // Without flips the mean improves less: the flips do part of the work.
  hp::SmoothingOptions noFlips;
  noFlips.delaunayFlips = false;
  auto again = hes_test::marchingCubesSphere(12.0, 1.0);
  const auto n = smooth(again->mesh, noFlips);
  EXPECT_EQ(n.flips, 0u);
  EXPECT_GT(r.after.meanMinAngleDeg, n.after.meanMinAngleDeg + 2.0);
}

TEST(MeshSmoothing, MakesANoisySphereRounder) {
  auto sphere = hes_test::marchingCubesSphere(12.0, 1.0);
  ASSERT_TRUE(sphere);
  auto& mesh = sphere->mesh;
  const auto centre = hes_test::radiusStats(mesh);
  hp::TriMesh::Point c(0, 0, 0);
  for (auto v : mesh.vertices())
    c += mesh.point(v);
  c /= double(mesh.n_vertices());
  hes_test::jitterRadially(mesh, {c[0], c[1], c[2]}, 0.6, 17);
  const auto noisy = hes_test::radiusStats(mesh);
  ASSERT_GT(noisy.stddev, 2.0 * centre.stddev) << "the jitter must dominate";

  // Taubin's filter passes more of the low frequencies, marching cubes' own ripples included.
  for (const auto& [method, factor] : {std::pair{hp::SmoothingMethod::Laplacian, 0.25},
                                       std::pair{hp::SmoothingMethod::Taubin, 0.5}}) {
    hp::TriMesh copy = mesh;
    hp::SmoothingOptions o;
    o.method = method;
    smooth(copy, o);
    const auto smoothed = hes_test::radiusStats(copy);
    EXPECT_LT(smoothed.stddev, factor * noisy.stddev) << int(method);
    EXPECT_LT(smoothed.stddev / smoothed.mean, factor * noisy.stddev / noisy.mean) << int(method);
  }
}

TEST(MeshSmoothing, KeepsCountsClosednessAndEulerCharacteristic) {
  auto sphere = hes_test::marchingCubesSphere(9.0, 0.0);
  ASSERT_TRUE(sphere);
  const auto before = hes_test::measure(sphere->mesh);
  ASSERT_EQ(before.euler(), 2);
  for (const auto w : {hs::LaplacianWeights::Uniform, hs::LaplacianWeights::Cotangent}) {
    for (const auto m : {hp::SmoothingMethod::Laplacian, hp::SmoothingMethod::Taubin}) {
      SCOPED_TRACE(testing::Message() << "weights " << int(w) << " method " << int(m));
      hp::TriMesh mesh = sphere->mesh;
      const auto r = smooth(mesh, withWeights(w, m));
      EXPECT_GT(r.flips, 0u);
      expectSameTopology(before, hes_test::measure(mesh));
      EXPECT_TRUE(hes_test::allPointsFinite(mesh));
    }
  }
}

TEST(MeshSmoothing, TaubinKeepsTheVolumeThatLaplacianLoses) {
  auto sphere = hes_test::marchingCubesSphere(10.0, 1.0);
  ASSERT_TRUE(sphere);
  hp::TriMesh laplacianMesh = sphere->mesh, taubinMesh = sphere->mesh;
  const auto laplacian = smooth(laplacianMesh, {});
  hp::SmoothingOptions o;
  o.method = hp::SmoothingMethod::Taubin;
  const auto taubin = smooth(taubinMesh, o);
  // Plain Laplacian smoothing shrinks a sphere of 10 mm (ten voxels) by about 14% in 25 rounds;
  // Taubin's leaves it within 1%.
  EXPECT_LT(laplacian.volumeChangePercent(), -5.0);
  EXPECT_LT(std::abs(taubin.volumeChangePercent()), 2.0);
  EXPECT_LT(std::abs(taubin.volumeChangePercent()),
            0.25 * std::abs(laplacian.volumeChangePercent()))
      << "laplacian " << laplacian.volumeChangePercent() << "%, taubin "
      << taubin.volumeChangePercent() << "%";
  EXPECT_NEAR(laplacian.volumeBeforeMl(), laplacian.before.volumeMm3 / 1000.0, 1e-12);
  EXPECT_NEAR(laplacian.volumeBeforeMl(), 4.0 / 3.0 * std::numbers::pi * 1.0, 0.05)
      << "a sphere of 10 mm holds 4.19 ml";
}

TEST(MeshSmoothing, CotangentWeightsSurviveDegenerateTriangles) {
  auto sphere = hes_test::marchingCubesSphere(8.0, 1.0);
  ASSERT_TRUE(sphere);
  const hp::TriMesh original = sphere->mesh;
  auto& mesh = sphere->mesh;
  // One triangle flattened onto a line (its corner almost on the opposite side's midpoint) and,
  // elsewhere, one vertex moved onto its neighbour: an angle of pi and a zero-length edge.
  auto f = *mesh.faces_begin();
  auto h = mesh.halfedge_handle(f);
  const auto a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
  const auto c = mesh.to_vertex_handle(mesh.next_halfedge_handle(h));
  mesh.set_point(c, (mesh.point(a) + mesh.point(b)) * 0.5 + hp::TriMesh::Point(1e-9, 0, 0));
  const auto far = hp::TriMesh::VertexHandle(int(mesh.n_vertices() / 2));
  const auto neighbour = *mesh.vv_range(far).begin();
  mesh.set_point(far, mesh.point(neighbour));
  const auto before = hes_test::measure(mesh);

  for (const bool flips : {false, true}) {
    auto o = withWeights(hs::LaplacianWeights::Cotangent, hp::SmoothingMethod::Laplacian);
    o.delaunayFlips = flips;
    hp::TriMesh clean = original;
    hp::TriMesh copy = mesh;
    const auto reference = smooth(clean, o);
    const auto r = smooth(copy, o);
    EXPECT_TRUE(hes_test::allPointsFinite(copy)) << "flips " << flips;
    EXPECT_TRUE(std::isfinite(r.after.volumeMm3));
    EXPECT_TRUE(std::isfinite(r.after.minAngleDeg));
    // Two bad vertices among about 800 change the volume no more than they would unsmoothed.
    EXPECT_NEAR(r.volumeChangePercent(), reference.volumeChangePercent(), 1.0);
    const auto after = hes_test::measure(copy);
    EXPECT_EQ(after.faces, before.faces);
    EXPECT_EQ(after.boundaryEdges, 0u);
    EXPECT_EQ(after.nonManifoldVertices, 0u);
  }
}

TEST(MeshSmoothing, ZeroRoundsChangesNothing) {
  auto sphere = hes_test::marchingCubesSphere(6.0, 0.0);
  ASSERT_TRUE(sphere);
  hp::TriMesh mesh = sphere->mesh;
  hp::SmoothingOptions o;
  o.rounds = 0;
  const auto r = smooth(mesh, o);
  EXPECT_EQ(r.rounds, 0);
  EXPECT_EQ(r.flips, 0u);
  EXPECT_EQ(r.volumeChangePercent(), 0.0);
  for (auto v : mesh.vertices())
    EXPECT_EQ(mesh.point(v), sphere->mesh.point(v));
}

TEST(MeshSmoothing, KeepsTheBorderOfAnOpenMeshInPlace) {
  // A flat fan with one interior vertex pushed up: it comes down, the rim stays.
  std::vector<glm::dvec3> points = {{0, 0, 1}};
  std::vector<glm::ivec3> triangles;
  for (int i = 0; i < 6; ++i) {
    const double t = i * std::numbers::pi / 3.0;
    points.push_back({2 * std::cos(t), 2 * std::sin(t), 0});
    triangles.push_back({0, 1 + i, 1 + (i + 1) % 6});
  }
  auto mesh = hes_test::makeMesh(points, triangles);
  const auto rim = mesh.point(hp::TriMesh::VertexHandle(3));
  smooth(mesh, {});
  EXPECT_LT(mesh.point(hp::TriMesh::VertexHandle(0))[2], 0.01);
  EXPECT_EQ(mesh.point(hp::TriMesh::VertexHandle(3)), rim);
}

TEST(MeshSmoothing, RefusesBadOptionsAndEmptyMeshes) {
  const auto refused = [](const hp::SmoothingOptions& o, const std::string& word) {
    const auto d = hp::MeshSmoothing::validate(o);
    ASSERT_TRUE(d.has_value()) << word;
    EXPECT_NE(d->format().find(word), std::string::npos) << d->format();
    hp::TriMesh mesh;
    EXPECT_TRUE(std::holds_alternative<sg::Diagnostic>(hp::MeshSmoothing(o).run(mesh)));
  };
  hp::SmoothingOptions o;
  o.rounds = -1;
  refused(o, "rounds");
  for (const double bad : {0.0, -0.5, 1.5, double(NAN), double(INFINITY)}) {
    o = {};
    o.relaxation = bad;
    refused(o, "relaxation");
  }
  for (const double bad : {0.2, -0.4, -1.5, double(NAN)}) {
    o = {};
    o.method = hp::SmoothingMethod::Taubin;
    o.taubinMu = bad;
    refused(o, "taubin_mu");
  }
  EXPECT_FALSE(hp::MeshSmoothing::validate({}).has_value());

  hp::TriMesh empty;
  auto result = hp::MeshSmoothing().run(empty);
  ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(result));
  EXPECT_NE(std::get<sg::Diagnostic>(result).format().find("no triangles"), std::string::npos);

  auto sphere = hes_test::marchingCubesSphere(5.0, 0.0);
  ASSERT_TRUE(sphere);
  sphere->mesh.set_point(hp::TriMesh::VertexHandle(3), {NAN, 0, 0});
  result = hp::MeshSmoothing().run(sphere->mesh);
  ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(result));
  EXPECT_NE(std::get<sg::Diagnostic>(result).format().find("non-finite"), std::string::npos);
}
