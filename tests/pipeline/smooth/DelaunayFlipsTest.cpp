// Delaunay-conforming edge flips on hand-made meshes and on a marching-cubes sphere.
#include <gtest/gtest.h>

#include "DelaunayFlips.h"
#include "SmoothTestMeshes.h"
#include "TestShapes.h"

namespace hp = hes::pipeline;
namespace hs = hes::pipeline::smooth;

namespace {

bool hasEdge(const hp::TriMesh& mesh, int a, int b) {
  return mesh.find_halfedge(hp::TriMesh::VertexHandle(a), hp::TriMesh::VertexHandle(b)).is_valid();
}

// A rhombus split along its long diagonal A-B: the angles at C and D are 152 degrees each.
// `lift` raises C and D out of the plane (a roof over A-B).
hp::TriMesh rhombus(double lift) {
  return hes_test::makeMesh({{-2, 0, 0}, {2, 0, 0}, {0, 0.5, lift}, {0, -0.5, lift}},
                            {{0, 1, 2}, {1, 0, 3}});
}

}  // namespace

TEST(DelaunayFlips, FlipsTheLongDiagonalOfAFlatRhombus) {
  auto mesh = rhombus(0.0);
  const auto ab = mesh.edge_handle(
      mesh.find_halfedge(hp::TriMesh::VertexHandle(0), hp::TriMesh::VertexHandle(1)));
  ASSERT_TRUE(hs::DelaunayFlips::violates(mesh, ab));
  ASSERT_EQ(hs::DelaunayFlips::countViolations(mesh), 1u);

  hs::DelaunayFlips flips;
  EXPECT_EQ(flips.run(mesh), 1u);
  EXPECT_FALSE(hasEdge(mesh, 0, 1));
  EXPECT_TRUE(hasEdge(mesh, 2, 3)) << "the short diagonal C-D replaces A-B";
  EXPECT_EQ(hs::DelaunayFlips::countViolations(mesh), 0u);
  EXPECT_EQ(mesh.n_faces(), 2u);
  EXPECT_EQ(mesh.n_edges(), 5u);
  // Both triangles still face +z, as before.
  mesh.request_face_normals();
  mesh.update_face_normals();
  for (auto f : mesh.faces())
    EXPECT_GT(mesh.normal(f)[2], 0.99);
  // A second run finds nothing to do.
  EXPECT_EQ(flips.run(mesh), 0u);
}

TEST(DelaunayFlips, LeavesADelaunayQuadAlone) {
  // The same rhombus split along its short diagonal is already Delaunay.
  auto mesh = hes_test::makeMesh({{-2, 0, 0}, {2, 0, 0}, {0, 0.5, 0}, {0, -0.5, 0}},
                                 {{0, 3, 2}, {3, 1, 2}});
  EXPECT_EQ(hs::DelaunayFlips::countViolations(mesh), 0u);
  hs::DelaunayFlips flips;
  EXPECT_EQ(flips.run(mesh), 0u);
  EXPECT_TRUE(hasEdge(mesh, 2, 3));
}

TEST(DelaunayFlips, RefusesAFlipThatWouldCutARidge) {
  // Lifted by 1.5 the opposite angles are still 103 degrees each (a violation), but the new
  // triangles would meet at 74 degrees: beyond the 45-degree cap, allowed under a 90-degree one.
  auto mesh = rhombus(1.5);
  ASSERT_EQ(hs::DelaunayFlips::countViolations(mesh), 1u);
  hs::DelaunayFlips capped;
  EXPECT_EQ(capped.run(mesh), 0u);
  EXPECT_TRUE(hasEdge(mesh, 0, 1));

  hs::DelaunayFlipOptions loose;
  loose.maxDihedralDeg = 90.0;
  hs::DelaunayFlips permissive(loose);
  EXPECT_EQ(permissive.run(mesh), 1u);
  EXPECT_TRUE(hasEdge(mesh, 2, 3));
}

TEST(DelaunayFlips, NeverFlipsATetrahedronIntoADuplicateEdge) {
  // A flat tetrahedron: the apex sits just above the base, so the base edges see an obtuse angle
  // at the apex and at the base's far corner; every flip would duplicate an existing edge.
  auto mesh = hes_test::makeMesh({{0, 0, 0}, {4, 0, 0}, {2, 3, 0}, {2, 1, 0.05}},
                                 {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}});
  ASSERT_GT(hs::DelaunayFlips::countViolations(mesh), 0u);
  hs::DelaunayFlips flips;
  EXPECT_EQ(flips.run(mesh), 0u);
  const auto s = hes_test::measure(mesh);
  EXPECT_EQ(s.edges, 6u);
  EXPECT_EQ(s.boundaryEdges, 0u);
  EXPECT_EQ(s.nonManifoldVertices, 0u);
}

TEST(DelaunayFlips, MakesAMarchingCubesSphereDelaunayAndKeepsItClosed) {
  auto sphere = hes_test::marchingCubesSphere(10.0, 1.0);
  ASSERT_TRUE(sphere);
  auto& mesh = sphere->mesh;
  const auto before = hes_test::measure(mesh);
  const std::size_t violations = hs::DelaunayFlips::countViolations(mesh);
  ASSERT_GT(violations, 50u) << "marching cubes leaves many non-Delaunay edges";

  hs::DelaunayFlips flips;
  const std::size_t done = flips.run(mesh);
  EXPECT_GE(done, violations / 2);
  EXPECT_LT(hs::DelaunayFlips::countViolations(mesh), violations / 20);

  const auto after = hes_test::measure(mesh);
  EXPECT_EQ(after.vertices, before.vertices);
  EXPECT_EQ(after.edges, before.edges);
  EXPECT_EQ(after.faces, before.faces);
  EXPECT_EQ(after.boundaryEdges, 0u);
  EXPECT_EQ(after.nonManifoldVertices, 0u);
  EXPECT_EQ(after.euler(), 2);
  EXPECT_EQ(after.degenerateFaces, 0u);
  EXPECT_NEAR(after.signedVolume, before.signedVolume, 0.01 * before.signedVolume);
}

TEST(DelaunayFlips, KeepsTheEdgeQuadsInStepWithTheMesh) {
  auto sphere = hes_test::marchingCubesSphere(9.0, 1.0);
  ASSERT_TRUE(sphere);
  auto& mesh = sphere->mesh;
  hs::EdgeQuads quads;
  quads.build(mesh);
  hs::DelaunayFlips flips;
  ASSERT_GT(flips.run(mesh, quads), 0u);
  hs::EdgeQuads fresh;
  fresh.build(mesh);
  ASSERT_EQ(quads.quads.size(), fresh.quads.size());
  std::size_t differ = 0;
  for (std::size_t e = 0; e < fresh.quads.size(); ++e) {
    const auto &a = quads.quads[e], &b = fresh.quads[e];
    if (a.p != b.p || a.q != b.q || a.a != b.a || a.b != b.b) ++differ;
  }
  EXPECT_EQ(differ, 0u) << "every flip updates its edge and the quad's four sides";
}
