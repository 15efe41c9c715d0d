#include <gtest/gtest.h>

#include <random>

#include "ClosedMeshBuilder.h"

namespace hp = hes::pipeline;

namespace {

hp::IndexedTriangles tetrahedron() {
  hp::IndexedTriangles t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return t;
}

// OpenMesh's own checked path, for comparison.
bool addFaces(const hp::IndexedTriangles& soup, hp::TriMesh& mesh) {
  std::vector<hp::TriMesh::VertexHandle> v;
  for (const auto& p : soup.points)
    v.push_back(mesh.add_vertex({p.x, p.y, p.z}));
  for (const auto& t : soup.triangles) {
    if (!mesh.add_face(v[t[0]], v[t[1]], v[t[2]]).is_valid()) return false;
  }
  return true;
}

// Every link of the half-edge structure agrees with every other, and the mesh has the same faces,
// edges and vertex fans as the one add_face builds.
void expectSameAsAddFace(const hp::IndexedTriangles& soup) {
  std::string failure;
  const auto built = hp::ClosedMeshBuilder::build(soup, failure);
  ASSERT_TRUE(built) << failure;
  const hp::TriMesh& m = built->mesh;
  hp::TriMesh reference;
  ASSERT_TRUE(addFaces(soup, reference));
  ASSERT_EQ(m.n_vertices(), reference.n_vertices());
  ASSERT_EQ(m.n_edges(), reference.n_edges());
  ASSERT_EQ(m.n_faces(), reference.n_faces());
  for (auto h : m.halfedges()) {
    ASSERT_EQ(m.opposite_halfedge_handle(m.opposite_halfedge_handle(h)), h);
    ASSERT_EQ(m.prev_halfedge_handle(m.next_halfedge_handle(h)), h);
    ASSERT_EQ(m.to_vertex_handle(h), m.from_vertex_handle(m.next_halfedge_handle(h)));
    ASSERT_EQ(m.face_handle(h), m.face_handle(m.next_halfedge_handle(h)));
    ASSERT_TRUE(m.face_handle(h).is_valid());
    ASSERT_EQ(m.next_halfedge_handle(m.next_halfedge_handle(m.next_halfedge_handle(h))), h);
  }
  for (auto f : m.faces()) {
    ASSERT_EQ(m.face_handle(m.halfedge_handle(f)), f);
    std::vector<int> a, b;
    for (auto v : m.fv_range(f))
      a.push_back(v.idx());
    for (auto v : reference.fv_range(reference.face_handle(f.idx())))
      b.push_back(v.idx());
    std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
    std::rotate(b.begin(), std::min_element(b.begin(), b.end()), b.end());
    ASSERT_EQ(a, b);
  }
  for (auto v : m.vertices()) {
    ASSERT_EQ(m.from_vertex_handle(m.halfedge_handle(v)), v);
    ASSERT_TRUE(m.is_manifold(v));
    ASSERT_FALSE(m.is_boundary(v));
    ASSERT_EQ(m.valence(v), reference.valence(reference.vertex_handle(v.idx())));
    ASSERT_EQ(m.point(v), reference.point(reference.vertex_handle(v.idx())));
  }
}

std::string refusal(const hp::IndexedTriangles& soup) {
  std::string failure;
  return hp::ClosedMeshBuilder::build(soup, failure) ? "built" : failure;
}

}  // namespace

TEST(ClosedMeshBuilder, BuildsWhatAddFaceBuilds) {
  expectSameAsAddFace(tetrahedron());
}

TEST(ClosedMeshBuilder, BuildsMarchingCubesOfNoiseLikeAddFace) {
  std::mt19937 random(5);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  hp::VolumeGeometry grid;
  grid.dims = {10, 9, 8};
  for (int trial = 0; trial < 5; ++trial) {
    const hp::MarchingCubes mc(grid, 0.5);
    const auto soup = mc.extract({0, 0, 0}, grid.dims, [&](int, float* s, std::ptrdiff_t stride) {
      for (int j = 0; j < grid.dims.y; ++j) {
        for (int i = 0; i < grid.dims.x; ++i)
          s[j * stride + i] = uniform(random);
      }
    });
    expectSameAsAddFace(soup);
  }
}

TEST(ClosedMeshBuilder, RefusesAnOpenSurface) {
  auto soup = tetrahedron();
  soup.triangles.pop_back();
  EXPECT_NE(refusal(soup).find("exactly two triangles"), std::string::npos);
}

TEST(ClosedMeshBuilder, RefusesAnEdgeOfFourTriangles) {
  auto soup = tetrahedron();
  // A second tetrahedron on edge 0-1 of the first.
  soup.points.push_back({0.5, -1, 0});
  soup.points.push_back({0.5, -1, 1});
  soup.triangles.push_back({0, 4, 1});
  soup.triangles.push_back({1, 4, 5});
  soup.triangles.push_back({0, 5, 4});
  soup.triangles.push_back({0, 1, 5});
  EXPECT_NE(refusal(soup).find("exactly two triangles"), std::string::npos);
}

TEST(ClosedMeshBuilder, RefusesTwoSurfacesPinchedAtAVertex) {
  auto soup = tetrahedron();
  // A mirrored copy that shares only vertex 0.
  soup.points.push_back({-1, 0, 0});
  soup.points.push_back({0, -1, 0});
  soup.points.push_back({0, 0, -1});
  soup.triangles.push_back({0, 4, 5});
  soup.triangles.push_back({0, 6, 4});
  soup.triangles.push_back({0, 5, 6});
  soup.triangles.push_back({4, 6, 5});
  EXPECT_NE(refusal(soup).find("separate fans"), std::string::npos);
}

TEST(ClosedMeshBuilder, RefusesBadIndicesAndUnusedVertices) {
  auto soup = tetrahedron();
  soup.triangles[0][1] = 9;
  EXPECT_NE(refusal(soup).find("does not exist"), std::string::npos);
  soup = tetrahedron();
  soup.points.push_back({5, 5, 5});
  EXPECT_NE(refusal(soup).find("no triangle"), std::string::npos);
  soup = tetrahedron();
  std::swap(soup.triangles[0][1], soup.triangles[0][2]);  // one face turned over
  EXPECT_NE(refusal(soup).find("exactly two triangles"), std::string::npos);
}
