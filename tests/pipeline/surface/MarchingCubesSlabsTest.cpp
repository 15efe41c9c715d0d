// Marching cubes in several slabs (on several threads) must give what one slab gives: the same
// points and triangles in the same order, and a pairing of half-edges that OpenMesh agrees with.
#include <gtest/gtest.h>

#include <random>

#include "ClosedMeshBuilder.h"
#include "MarchingCubes.h"

namespace hp = hes::pipeline;

namespace {

struct Field {
  hp::VolumeGeometry grid;
  std::vector<float> values;

  hp::MarchingCubes::SliceSource source() const {
    return [this](int k, float* samples, std::ptrdiff_t stride) {
      const auto& d = grid.dims;
      for (int j = 0; j < d.y; ++j) {
        for (int i = 0; i < d.x; ++i)
          samples[j * stride + i] = values[(std::size_t(k) * d.y + j) * d.x + i];
      }
    };
  }
};

Field noise(const glm::ivec3& dims, unsigned seed, bool mirrored) {
  Field f;
  f.grid.dims = dims;
  f.grid.spacing = {0.8, 0.7, 2.5};
  // A mirrored direction flips every triangle, which the pairing must follow.
  if (mirrored) f.grid.direction = glm::dmat3(-1, 0, 0, 0, 1, 0, 0, 0, 1);
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  f.values.resize(std::size_t(dims.x) * dims.y * dims.z);
  for (float& v : f.values)
    v = uniform(random);
  return f;
}

// The mesh's faces, each as its vertex ids from the smallest, and its half-edge links checked.
std::vector<std::array<int, 3>> checkedFaces(const hp::TriMesh& m) {
  for (auto h : m.halfedges()) {
    EXPECT_EQ(m.prev_halfedge_handle(m.next_halfedge_handle(h)), h);
    EXPECT_EQ(m.to_vertex_handle(h), m.from_vertex_handle(m.next_halfedge_handle(h)));
    EXPECT_EQ(m.from_vertex_handle(h), m.to_vertex_handle(m.opposite_halfedge_handle(h)));
  }
  for (auto v : m.vertices()) {
    EXPECT_EQ(m.from_vertex_handle(m.halfedge_handle(v)), v);
    EXPECT_TRUE(m.is_manifold(v));
    EXPECT_FALSE(m.is_boundary(v));
  }
  std::vector<std::array<int, 3>> faces;
  for (auto f : m.faces()) {
    std::array<int, 3> ids{};
    int i = 0;
    for (auto v : m.fv_range(f))
      ids[i++] = v.idx();
    std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
    faces.push_back(ids);
  }
  return faces;
}

}  // namespace

TEST(MarchingCubesSlabs, GiveWhatOneSlabGives) {
  for (const bool mirrored : {false, true}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      const Field f = noise({9, 8, 13}, seed, mirrored);
      const hp::MarchingCubes mc(f.grid, 0.5);
      const auto one = mc.extract({0, 0, 0}, f.grid.dims, f.source());
      std::string failure;
      const auto reference = hp::ClosedMeshBuilder::build(one, failure);
      ASSERT_TRUE(reference) << failure;
      const auto referenceFaces = checkedFaces(reference->mesh);
      for (const int slabs : {2, 3, 5, 14}) {
        SCOPED_TRACE(testing::Message() << "seed " << seed << ", " << slabs << " slabs");
        const auto parts = mc.extractSlabs(
            {0, 0, 0}, f.grid.dims, [&] { return f.source(); }, slabs);
        ASSERT_EQ(parts.slabs.size(), std::size_t(std::min(slabs, f.grid.dims.z + 1)));
        ASSERT_TRUE(parts.failure.empty()) << parts.failure;
        const auto merged = parts.merge();
        ASSERT_EQ(merged.points, one.points);
        ASSERT_EQ(merged.triangles, one.triangles);
        const auto mesh = hp::ClosedMeshBuilder::build(parts, failure);
        ASSERT_TRUE(mesh) << failure;
        EXPECT_EQ(mesh->mesh.n_edges(), reference->mesh.n_edges());
        EXPECT_EQ(checkedFaces(mesh->mesh), referenceFaces);
        // Written slab by slab or from the merge: one mesh.
        const auto fromMerge = hp::ClosedMeshBuilder::build(merged, failure);
        ASSERT_TRUE(fromMerge) << failure;
        for (auto h : mesh->mesh.halfedges()) {
          ASSERT_EQ(mesh->mesh.to_vertex_handle(h), fromMerge->mesh.to_vertex_handle(h));
          ASSERT_EQ(mesh->mesh.next_halfedge_handle(h), fromMerge->mesh.next_halfedge_handle(h));
        }
      }
    }
  }
}

// Work weights move the seams, never the surface; all the work in one slice is the worst case.
TEST(MarchingCubesSlabs, LopsidedWorkStillGivesTheSameSurface) {
  const Field f = noise({7, 7, 20}, 11, false);
  const hp::MarchingCubes mc(f.grid, 0.5);
  const auto one = mc.extract({0, 0, 0}, f.grid.dims, f.source());
  for (const int hot : {0, 10, 19}) {
    std::vector<std::uint32_t> work(20, 0);
    work[std::size_t(hot)] = 1000;
    const auto parts = mc.extractSlabs(
        {0, 0, 0}, f.grid.dims, [&] { return f.source(); }, 4, work);
    ASSERT_EQ(parts.slabs.size(), 4u);
    // All the work at the first slice leaves the first slab a sliver.
    if (hot == 0) {
      const auto even = mc.extractSlabs(
          {0, 0, 0}, f.grid.dims, [&] { return f.source(); }, 4);
      EXPECT_LT(parts.slabs[0].triangles.size(), even.slabs[0].triangles.size());
    }
    const auto merged = parts.merge();
    EXPECT_EQ(merged.triangles, one.triangles) << "work at slice " << hot;
    std::string failure;
    EXPECT_TRUE(hp::ClosedMeshBuilder::build(parts, failure)) << failure;
  }
}

// The pairing marching cubes hands over is checked against the triangles it came with.
TEST(MarchingCubesSlabs, ABrokenPairingIsRefused) {
  const Field f = noise({6, 6, 6}, 3, false);
  const hp::MarchingCubes mc(f.grid, 0.5);
  auto soup = mc.extract({0, 0, 0}, f.grid.dims, f.source());
  std::string failure;
  auto cut = soup;
  cut.halfedgeIds.pop_back();
  EXPECT_FALSE(hp::ClosedMeshBuilder::build(cut, failure));
  EXPECT_NE(failure.find("pairing"), std::string::npos) << failure;
  auto failed = soup;
  failed.pairingFailure = "internal error: test";
  EXPECT_FALSE(hp::ClosedMeshBuilder::build(failed, failure));
  EXPECT_EQ(failure, "internal error: test");
  // Without its pairing the soup takes the searching path, to the same faces.
  auto plain = soup;
  plain.halfedgeIds.clear();
  plain.edgeCount = 0;
  const auto searched = hp::ClosedMeshBuilder::build(plain, failure);
  const auto paired = hp::ClosedMeshBuilder::build(soup, failure);
  ASSERT_TRUE(searched && paired);
  EXPECT_EQ(checkedFaces(searched->mesh), checkedFaces(paired->mesh));
}
