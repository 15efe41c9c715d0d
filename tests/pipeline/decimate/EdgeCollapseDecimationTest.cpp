// EdgeCollapseDecimation: exact counts, closed manifold results with the input's topology, no
// folded triangles, quadric error keeping shape better than edge length, bad targets refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "CollapseQueue.h"
#include "DecimateTestMeshes.h"
#include "EdgeCollapseDecimation.h"
#include "Quadric.h"
#include "TestShapes.h"
#include "hes_test/TestEnvironment.h"

namespace hp = hes::pipeline;
using hes_test::measure;
using Point = hp::TriMesh::Point;

namespace {

const glm::dvec3 kCentre{-40.0 + 24.3, 12.5 + 23.9, 300.0 + 24.1};

sg::ref_ptr<hp::SurfaceMesh> sphere(double radius) {
  return hes_test::marchingCubesShape(
      {50, 50, 50}, 1.0, [&](const glm::dvec3& p) { return glm::length(p - kCentre) <= radius; });
}

// A box turned off the grid's axes, so its flat faces and sharp edges are not lattice-aligned.
sg::ref_ptr<hp::SurfaceMesh> turnedBox() {
  const double c = std::cos(0.4), s = std::sin(0.4);
  return hes_test::marchingCubesShape({50, 50, 50}, 1.0, [&](const glm::dvec3& p) {
    const glm::dvec3 d = p - kCentre;
    const glm::dvec3 q{c * d.x + s * d.y, -s * d.x + c * d.y, d.z};
    const glm::dvec3 r{q.x, c * q.y + s * q.z, -s * q.y + c * q.z};
    return std::abs(r.x) <= 16.0 && std::abs(r.y) <= 11.0 && std::abs(r.z) <= 7.0;
  });
}

sg::ref_ptr<hp::SurfaceMesh> torus() {
  return hes_test::marchingCubesShape({50, 50, 30}, 1.0, [&](const glm::dvec3& p) {
    const glm::dvec3 d = p - glm::dvec3(kCentre.x, kCentre.y, 300.0 + 14.6);
    const double ring = std::hypot(d.x, d.y) - 14.0;
    return ring * ring + d.z * d.z <= 36.0;
  });
}

std::variant<hp::DecimationReport, sg::Diagnostic> decimate(hp::TriMesh& mesh,
                                                            hp::DecimationMethod method,
                                                            std::size_t target) {
  hp::DecimationOptions options;
  options.method = method;
  options.targetTriangles = target;
  return hp::EdgeCollapseDecimation(options).run(mesh);
}

hp::DecimationReport decimateOk(hp::TriMesh& mesh, hp::DecimationMethod method,
                                std::size_t target) {
  auto result = decimate(mesh, method, target);
  if (auto* d = std::get_if<sg::Diagnostic>(&result)) {
    ADD_FAILURE() << d->format();
    return {};
  }
  return std::get<hp::DecimationReport>(result);
}

std::string refusal(hp::TriMesh& mesh, std::size_t target) {
  auto result = decimate(mesh, hp::DecimationMethod::EdgeLength, target);
  if (auto* d = std::get_if<sg::Diagnostic>(&result)) return d->format();
  return "no error";
}

// Closed (every edge between two triangles), manifold, no degenerate triangle, outward, and the
// topology of the input (Euler characteristic).
void expectSound(const hp::TriMesh& mesh, long euler, std::size_t triangles) {
  const auto s = measure(mesh);
  EXPECT_EQ(s.faces, triangles);
  EXPECT_EQ(s.boundaryEdges, 0u);
  EXPECT_EQ(s.nonManifoldVertices, 0u);
  EXPECT_EQ(2 * s.edges, 3 * s.faces) << "every edge between exactly two triangles";
  EXPECT_EQ(s.euler(), euler);
  EXPECT_EQ(s.degenerateFaces, 0u);
  EXPECT_GT(s.signedVolume, 0.0);
}

// Faces whose normal points towards the centre of a convex, star-shaped input.
std::size_t inwardFaces(const hp::TriMesh& mesh, const glm::dvec3& centre) {
  const Point c(centre.x, centre.y, centre.z);
  std::size_t inward = 0;
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge_handle(f);
    const Point a = mesh.point(mesh.from_vertex_handle(h));
    const Point b = mesh.point(mesh.to_vertex_handle(h));
    const Point d = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
    const Point n = OpenMesh::cross(b - a, d - a);
    if (OpenMesh::dot(n, (a + b + d) / 3.0 - c) <= 0.0) ++inward;
  }
  return inward;
}

class BothMethods : public testing::TestWithParam<hp::DecimationMethod> {};

}  // namespace

TEST_P(BothMethods, SphereToAnExactCountStaysClosedRoundAndOutward) {
  const auto input = sphere(20.0);
  ASSERT_TRUE(input);
  const auto before = measure(input->mesh);
  ASSERT_EQ(before.euler(), 2);
  for (std::size_t target : {std::size_t(2000), std::size_t(300), std::size_t(40)}) {
    hp::TriMesh mesh = input->mesh;
    const auto report = decimateOk(mesh, GetParam(), target);
    expectSound(mesh, 2, target);
    EXPECT_EQ(report.trianglesIn, before.faces);
    EXPECT_EQ(report.trianglesOut, target);
    EXPECT_EQ(report.collapses, (before.faces - target) / 2);
    EXPECT_EQ(inwardFaces(mesh, kCentre), 0u) << target << " triangles";
    EXPECT_EQ(hes_test::flippedAgainstNearestInput(input->mesh, mesh), 0u);
    const double volume = measure(mesh).signedVolume;
    EXPECT_NEAR(report.volumeOut, volume, 1e-6 * volume);
    EXPECT_NEAR(report.volumeIn, before.signedVolume, 1e-6 * volume);
    // Midpoints lie inside a convex surface, so edge length shrinks it as it coarsens (as ITK's
    // filter does); quadric placement stays on it. At 40 triangles only the shape is left.
    const bool quadric = GetParam() == hp::DecimationMethod::Quadric;
    const double tolerance = target == 2000 ? 0.02 : target == 300 ? (quadric ? 0.02 : 0.08) : 0.5;
    EXPECT_NEAR(volume / before.signedVolume, 1.0, tolerance) << target << " triangles";
    std::printf("%s sphere %zu -> %zu: volume %+.2f%%, %zu rejected\n", hp::toString(GetParam()),
                before.faces, target, report.volumeChangePercent(), report.rejectedCollapses);
  }
}

TEST_P(BothMethods, TorusKeepsItsHandleAndRefusesACountItCannotReach) {
  const auto input = torus();
  ASSERT_TRUE(input);
  ASSERT_EQ(measure(input->mesh).euler(), 0);
  hp::TriMesh mesh = input->mesh;
  decimateOk(mesh, GetParam(), 200);
  expectSound(mesh, 0, 200);
  EXPECT_EQ(hes_test::flippedAgainstNearestInput(input->mesh, mesh), 0u);

  // A torus needs at least 14 triangles (Csaszar's): 4 is out of reach.
  mesh = input->mesh;
  auto result = decimate(mesh, GetParam(), 4);
  ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(result));
  const std::string message = std::get<sg::Diagnostic>(result).format();
  EXPECT_NE(message.find("cannot reach 4 triangles"), std::string::npos) << message;
  EXPECT_NE(message.find("no collapse is legal"), std::string::npos) << message;
  // Left valid where it stopped.
  const auto s = measure(mesh);
  EXPECT_GE(s.faces, 14u);
  expectSound(mesh, 0, s.faces);
}

INSTANTIATE_TEST_SUITE_P(Decimation, BothMethods,
                         testing::Values(hp::DecimationMethod::EdgeLength,
                                         hp::DecimationMethod::Quadric),
                         [](const auto& param) {
                           return param.param == hp::DecimationMethod::Quadric ? "Quadric"
                                                                               : "EdgeLength";
                         });

TEST(Decimation, ChaosLiverToThePapersTwoCounts) {
  const auto file = hes_test::sharedData() / "chaos-mr-t2spir-1/liver_mask.mha";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  // Smoothed by a voxel, as the pipeline's smoothing would leave it: no terraces to fold.
  const auto input = hes_test::marchingCubesOfMask(file, 1.25);
  ASSERT_TRUE(input);
  const auto before = measure(input->mesh);
  ASSERT_EQ(before.boundaryEdges, 0u);
  for (auto method : {hp::DecimationMethod::EdgeLength, hp::DecimationMethod::Quadric}) {
    for (std::size_t target : {std::size_t(12000), std::size_t(750)}) {
      hp::TriMesh mesh = input->mesh;
      const auto report = decimateOk(mesh, method, target);
      SCOPED_TRACE(std::string(hp::toString(method)) + " to " + std::to_string(target));
      expectSound(mesh, before.euler(), target);
      // CHAOS slices are 7.7 mm apart, so even smoothed the surface keeps steps; a coarse triangle
      // bridging one meets the step's wall edge-on (cosine near 0, down to -0.15 here). A fold,
      // as the per-collapse test alone let through, gives a cosine near -1 (8 edge-length and 2
      // quadric triangles at 12000 without the region test).
      // At 750 triangles (edges of 15 mm) the two sheets of a flap thinner than that can pass
      // through each other, and a triangle of one then lies nearest to the other: not a fold
      // (its neighbours and its own region agree with it), and rare.
      EXPECT_LE(hes_test::flippedAgainstNearestInput(input->mesh, mesh, -0.5),
                target == 12000 ? 0u : 2u);
      EXPECT_LT(std::abs(report.volumeChangePercent()), target == 12000 ? 1.0 : 5.0);
      std::printf("chaos %s %zu -> %zu: volume %+.2f%%, %zu rejected\n", hp::toString(method),
                  before.faces, target, report.volumeChangePercent(), report.rejectedCollapses);
    }
  }
}

TEST(Decimation, ChaosLiverUnsmoothedTerracesStaySound) {
  const auto file = hes_test::sharedData() / "chaos-mr-t2spir-1/liver_mask.mha";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  const auto input = hes_test::marchingCubesOfMask(file, 0.0);
  ASSERT_TRUE(input);
  const long euler = measure(input->mesh).euler();
  for (auto method : {hp::DecimationMethod::EdgeLength, hp::DecimationMethod::Quadric}) {
    hp::TriMesh mesh = input->mesh;
    decimateOk(mesh, method, 750);
    SCOPED_TRACE(hp::toString(method));
    expectSound(mesh, euler, 750);
    // Unsmoothed, the surface is a stack of 7.7 mm slabs, and the triangle nearest to a coarse
    // one is often a tread or a riser at 45 degrees or more to it; the input's mean orientation
    // over a slab's height is the fair reference.
    EXPECT_LE(hes_test::flippedAgainstInputNearby(input->mesh, mesh, 8.0), 2u);
  }
}

TEST(Decimation, QuadricKeepsABoxCloserThanEdgeLength) {
  const auto input = turnedBox();
  ASSERT_TRUE(input);
  const auto before = measure(input->mesh);
  double distance[2], volume[2];
  for (auto method : {hp::DecimationMethod::EdgeLength, hp::DecimationMethod::Quadric}) {
    hp::TriMesh mesh = input->mesh;
    const auto report = decimateOk(mesh, method, 120);
    expectSound(mesh, 2, 120);
    const int m = method == hp::DecimationMethod::Quadric;
    distance[m] = hes_test::meanDistanceToSurface(input->mesh, mesh);
    volume[m] = std::abs(report.volumeChangePercent());
    std::printf("box %s %zu -> 120: mean distance %.3f mm, volume %+.2f%%\n", hp::toString(method),
                before.faces, distance[m], report.volumeChangePercent());
  }
  EXPECT_LT(distance[1], 0.5 * distance[0]);
  EXPECT_LT(volume[1], volume[0]);
}

TEST(Decimation, RefusesBadTargetsAndSurfacesLeavingTheMeshAlone) {
  const auto input = sphere(8.0);
  ASSERT_TRUE(input);
  hp::TriMesh mesh = input->mesh;
  const std::size_t faces = mesh.n_faces();
  std::string message = refusal(mesh, 301);
  EXPECT_NE(message.find("decimate"), std::string::npos) << message;
  EXPECT_NE(message.find("301"), std::string::npos) << message;
  EXPECT_NE(message.find("even"), std::string::npos) << message;
  message = refusal(mesh, faces + 2);
  EXPECT_NE(message.find("only " + std::to_string(faces)), std::string::npos) << message;
  message = refusal(mesh, 2);
  EXPECT_NE(message.find("at least 4"), std::string::npos) << message;
  message = refusal(mesh, 0);
  EXPECT_NE(message.find("at least 4"), std::string::npos) << message;
  EXPECT_EQ(mesh.n_faces(), faces);

  hp::TriMesh nan = input->mesh;
  nan.set_point(OpenMesh::VertexHandle(7), Point(std::nan(""), 0.0, 0.0));
  message = refusal(nan, 100);
  EXPECT_NE(message.find("vertex 7 has a non-finite coordinate"), std::string::npos) << message;

  hp::TriMesh open = input->mesh;
  open.delete_face(OpenMesh::FaceHandle(0), false);
  open.garbage_collection();
  message = refusal(open, 100);
  EXPECT_NE(message.find("needs a closed surface, but 3 edges"), std::string::npos) << message;
  EXPECT_EQ(open.n_faces(), faces - 1);

  hp::TriMesh empty;
  EXPECT_NE(refusal(empty, 100).find("no triangles"), std::string::npos);

  hp::DecimationOptions options;
  options.minNormalCosine = 2.0;
  options.targetTriangles = 100;
  auto result = hp::EdgeCollapseDecimation(options).run(mesh);
  ASSERT_TRUE(std::holds_alternative<sg::Diagnostic>(result));
  EXPECT_NE(std::get<sg::Diagnostic>(result).format().find("cosine"), std::string::npos);
}

TEST(Decimation, TheInputsOwnCountIsANoOp) {
  const auto input = sphere(8.0);
  ASSERT_TRUE(input);
  hp::TriMesh mesh = input->mesh;
  const auto report = decimateOk(mesh, hp::DecimationMethod::Quadric, mesh.n_faces());
  EXPECT_EQ(report.collapses, 0u);
  EXPECT_EQ(report.volumeChangePercent(), 0.0);
  ASSERT_EQ(mesh.n_vertices(), input->mesh.n_vertices());
  for (auto v : mesh.vertices())
    EXPECT_EQ(mesh.point(v), input->mesh.point(v));
}

TEST(Decimation, RecomputesNormalsAndReportsProgress) {
  const auto input = sphere(12.0);
  ASSERT_TRUE(input);
  hp::TriMesh mesh = input->mesh;
  mesh.request_vertex_normals();
  mesh.request_face_normals();
  std::vector<double> fractions;
  hp::DecimationOptions options;
  options.targetTriangles = 500;
  options.progress = [&](double f) { fractions.push_back(f); };
  ASSERT_TRUE(
      std::holds_alternative<hp::DecimationReport>(hp::EdgeCollapseDecimation(options).run(mesh)));
  ASSERT_GE(fractions.size(), 10u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);
  const Point c(kCentre.x, kCentre.y, kCentre.z);
  for (auto v : mesh.vertices()) {
    EXPECT_NEAR(mesh.normal(v).norm(), 1.0, 1e-9);
    EXPECT_GT(OpenMesh::dot(mesh.normal(v), (mesh.point(v) - c).normalized()), 0.9);
  }
}

TEST(Quadric, ThreePlanesMeetAtTheirCorner) {
  using hp::Quadric;
  // x = 1, y = -2, z = 3 (n.p + d = 0).
  const Quadric q = Quadric::plane({1, 0, 0}, -1.0, 2.0) + Quadric::plane({0, 1, 0}, 2.0, 1.0) +
                    Quadric::plane({0, 0, 1}, -3.0, 0.5);
  const auto corner = q.minimiser();
  ASSERT_TRUE(corner);
  EXPECT_NEAR((*corner - Point(1, -2, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(q.error(*corner), 0.0, 1e-12);
  // Weighted squared distances: 2 * 1^2 + 1 * 2^2 + 0.5 * 3^2.
  EXPECT_NEAR(q.error(Point(0, 0, 0)), 2.0 + 4.0 + 4.5, 1e-12);
  // Two planes meet in a line and one plane is its own minimiser everywhere: no single point.
  EXPECT_FALSE(
      (Quadric::plane({1, 0, 0}, -1.0, 1.0) + Quadric::plane({0, 1, 0}, 2.0, 1.0)).minimiser());
  const double s = std::sqrt(0.5);
  EXPECT_FALSE(
      (Quadric::plane({s, s, 0}, 0.0, 1.0) + Quadric::plane({s, s, 1e-9}, 0.0, 1.0)).minimiser());
}

TEST(CollapseQueue, PopsInCostOrderAfterRecostingAndRemoval) {
  hp::CollapseQueue queue(6);
  for (std::uint32_t e = 0; e < 5; ++e)
    queue.pushUnordered(e, 10.0 - double(e));
  queue.heapify();
  queue.push(4, 20.0);  // re-costed upwards
  queue.push(0, 1.0);   // and downwards
  queue.remove(3);
  queue.remove(3);     // twice is harmless
  queue.push(5, 8.0);  // a tie with edge 2: the lower index first
  EXPECT_EQ(queue.entries(), 5u);
  EXPECT_FALSE(queue.contains(3));
  std::uint32_t edge = 0;
  double cost = 0.0;
  std::vector<std::uint32_t> order;
  while (queue.pop(edge, cost))
    order.push_back(edge);
  EXPECT_EQ(order, (std::vector<std::uint32_t>{0, 2, 5, 1, 4}));
  EXPECT_EQ(cost, 20.0);
  EXPECT_EQ(queue.entries(), 0u);
}

TEST(CollapseQueue, KeepsHeapOrderUnderManyRandomUpdates) {
  const std::uint32_t edges = 1000;
  hp::CollapseQueue queue(edges);
  std::vector<double> costs(edges, -1.0);  // -1: not queued
  std::uint32_t state = 12345;
  auto next = [&] { return (state = state * 1664525u + 1013904223u) >> 8; };
  for (int i = 0; i < 20000; ++i) {
    const std::uint32_t e = next() % edges;
    if (next() % 4 == 0) {
      queue.remove(e);
      costs[e] = -1.0;
    } else {
      costs[e] = double(next() % 5000);
      queue.push(e, costs[e]);
    }
  }
  std::uint32_t edge = 0;
  double cost = 0.0, last = -1.0;
  std::size_t popped = 0;
  while (queue.pop(edge, cost)) {
    EXPECT_EQ(cost, costs[edge]);
    EXPECT_GE(cost, last);
    last = cost;
    costs[edge] = -1.0;
    ++popped;
  }
  EXPECT_EQ(std::count(costs.begin(), costs.end(), -1.0), std::ptrdiff_t(edges));
  EXPECT_GT(popped, 500u);
}
