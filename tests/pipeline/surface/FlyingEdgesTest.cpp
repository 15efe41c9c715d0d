// Flying edges writes OpenMesh's half-edge structure itself: each test checks that structure link
// by link and against the mesh that OpenMesh's own add_face builds from the same triangles.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include "FlyingEdges.h"

namespace hp = hes::pipeline;

namespace {

struct Soup {
  std::vector<glm::dvec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

Soup soupOf(const hp::TriMesh& m) {
  Soup s;
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    s.points.emplace_back(p[0], p[1], p[2]);
  }
  for (auto f : m.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto h : m.fh_range(f)) {
      if (k < 3) t[k] = std::uint32_t(m.from_vertex_handle(h).idx());
      ++k;
    }
    EXPECT_EQ(k, 3) << "face " << f.idx();
    s.triangles.push_back(t);
  }
  return s;
}

// A closed, consistently oriented 2-manifold, checked on the triangles alone: every directed edge
// once with its reverse once, and around every vertex one cycle of triangles. Gives V - E + F.
::testing::AssertionResult closedManifold(const Soup& soup, long* euler) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  std::vector<std::map<std::uint32_t, std::uint32_t>> link(soup.points.size());
  for (const auto& t : soup.triangles) {
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3], c = t[(i + 2) % 3];
      if (a >= soup.points.size()) return ::testing::AssertionFailure() << "index out of range";
      if (a == b) return ::testing::AssertionFailure() << "repeated vertex " << a;
      if (++directed[{a, b}] > 1) {
        return ::testing::AssertionFailure() << "directed edge " << a << "-" << b << " twice";
      }
      if (!link[a].emplace(b, c).second) {
        return ::testing::AssertionFailure() << "vertex " << a << " fans twice from " << b;
      }
    }
  }
  for (const auto& [edge, count] : directed) {
    if (!directed.count({edge.second, edge.first})) {
      return ::testing::AssertionFailure()
             << "edge " << edge.first << "-" << edge.second << " has one face";
    }
  }
  for (std::size_t v = 0; v < link.size(); ++v) {
    if (link[v].empty()) return ::testing::AssertionFailure() << "unused vertex " << v;
    std::size_t steps = 0;
    std::uint32_t at = link[v].begin()->first;
    do {
      auto it = link[v].find(at);
      if (it == link[v].end()) return ::testing::AssertionFailure() << "open fan at " << v;
      at = it->second;
      ++steps;
    } while (at != link[v].begin()->first && steps <= link[v].size());
    if (steps != link[v].size()) {
      return ::testing::AssertionFailure() << "vertex " << v << " joins several fans";
    }
  }
  *euler = long(soup.points.size()) - long(directed.size() / 2) + long(soup.triangles.size());
  return ::testing::AssertionSuccess();
}

// Every link of the half-edge structure agrees with every other, and the mesh has the faces,
// edges, fans and points of the one add_face builds.
void expectSameAsAddFace(const hp::TriMesh& m) {
  const Soup soup = soupOf(m);
  hp::TriMesh reference;
  std::vector<hp::TriMesh::VertexHandle> v;
  for (const auto& p : soup.points)
    v.push_back(reference.add_vertex({p.x, p.y, p.z}));
  for (const auto& t : soup.triangles)
    ASSERT_TRUE(reference.add_face(v[t[0]], v[t[1]], v[t[2]]).is_valid());
  ASSERT_EQ(m.n_edges(), reference.n_edges());
  for (auto h : m.halfedges()) {
    ASSERT_EQ(m.prev_halfedge_handle(m.next_halfedge_handle(h)), h);
    ASSERT_EQ(m.to_vertex_handle(h), m.from_vertex_handle(m.next_halfedge_handle(h)));
    ASSERT_EQ(m.from_vertex_handle(h), m.to_vertex_handle(m.opposite_halfedge_handle(h)));
    ASSERT_EQ(m.face_handle(h), m.face_handle(m.next_halfedge_handle(h)));
    ASSERT_TRUE(m.face_handle(h).is_valid());
    ASSERT_EQ(m.next_halfedge_handle(m.next_halfedge_handle(m.next_halfedge_handle(h))), h);
  }
  for (auto f : m.faces())
    ASSERT_EQ(m.face_handle(m.halfedge_handle(f)), f);
  for (auto vh : m.vertices()) {
    ASSERT_EQ(m.from_vertex_handle(m.halfedge_handle(vh)), vh);
    ASSERT_TRUE(m.is_manifold(vh));
    ASSERT_FALSE(m.is_boundary(vh));
    ASSERT_EQ(m.valence(vh), reference.valence(reference.vertex_handle(vh.idx())));
  }
}

double signedVolume(const Soup& soup) {
  double v = 0.0;
  for (const auto& t : soup.triangles) {
    v += glm::dot(soup.points[t[0]], glm::cross(soup.points[t[1]], soup.points[t[2]])) / 6.0;
  }
  return v;
}

sg::ref_ptr<hp::SurfaceMesh> fieldMesh(const hp::VolumeGeometry& grid,
                                       const std::vector<float>& values, double iso) {
  const glm::ivec3 dims = grid.dims;
  std::string failure;
  auto mesh = hp::FlyingEdges::extractField(
      grid, iso, {0, 0, 0}, dims,
      [&]() -> hp::FlyingEdges::SliceSource {
        return [&](int k, float* samples, std::ptrdiff_t stride) {
          for (int j = 0; j < dims.y; ++j) {
            for (int i = 0; i < dims.x; ++i)
              samples[j * stride + i] = values[(std::size_t(k) * dims.y + j) * dims.x + i];
          }
        };
      },
      failure);
  EXPECT_TRUE(mesh) << failure;
  return mesh;
}

sg::ref_ptr<hp::SurfaceMesh> fieldMesh(const glm::ivec3& dims, const std::vector<float>& values,
                                       double iso) {
  hp::VolumeGeometry grid;
  grid.dims = dims;
  return fieldMesh(grid, values, iso);
}

sg::ref_ptr<hp::SurfaceMesh> maskMesh(const hp::LabelVolume& mask, double iso) {
  std::string failure;
  auto mesh = hp::FlyingEdges::extractMask(mask, iso, failure);
  EXPECT_TRUE(mesh) << failure;
  return mesh;
}

std::vector<float> noise(const glm::ivec3& dims, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  std::vector<float> values(std::size_t(dims.x) * dims.y * dims.z);
  for (float& v : values)
    v = uniform(random);
  return values;
}

sg::ref_ptr<hp::LabelVolume> randomMask(const hp::VolumeGeometry& grid, double density,
                                        std::mt19937& random) {
  auto mask = hp::LabelVolume::create(grid, std::uint8_t(0));
  std::bernoulli_distribution in(density);
  // Inside voxels carry any non-zero label, as a mask from another tool may.
  for (auto& v : mask->voxels)
    v = in(random) ? std::uint8_t(1 + random() % 255) : std::uint8_t(0);
  return mask;
}

void expectSameMesh(const hp::TriMesh& a, const hp::TriMesh& b) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  // Equal up to rounding: a mask against the grid's x border is read from a padded copy, whose
  // points are summed from another corner.
  for (auto v : a.vertices())
    ASSERT_LT((a.point(v) - b.point(b.vertex_handle(v.idx()))).norm(), 1e-9);
  for (auto h : a.halfedges()) {
    ASSERT_EQ(a.to_vertex_handle(h), b.to_vertex_handle(b.halfedge_handle(h.idx())));
    ASSERT_EQ(a.next_halfedge_handle(h).idx(),
              b.next_halfedge_handle(b.halfedge_handle(h.idx())).idx());
  }
}

}  // namespace

// Noise puts every case and every ambiguous face, joined or not, into one volume.
TEST(FlyingEdges, RandomFieldsGiveClosedManifoldsLikeAddFace) {
  const glm::ivec3 dims(11, 9, 10);
  for (unsigned trial = 0; trial < 20; ++trial) {
    const auto mesh = fieldMesh(dims, noise(dims, 1234 + trial), 0.5);
    ASSERT_TRUE(mesh);
    ASSERT_GT(mesh->mesh.n_faces(), 0u);
    const Soup soup = soupOf(mesh->mesh);
    long euler = 0;
    ASSERT_TRUE(closedManifold(soup, &euler)) << "trial " << trial;
    EXPECT_EQ(euler % 2, 0);
    EXPECT_GT(signedVolume(soup), 0.0);
    expectSameAsAddFace(mesh->mesh);
  }
}

// Values on a coarse ladder hit the iso value and the face-centre tie exactly.
TEST(FlyingEdges, TiesAtTheIsoValueStayManifold) {
  std::mt19937 random(99);
  const glm::ivec3 dims(12, 12, 12);
  std::uniform_int_distribution<int> step(0, 4);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<float> values(std::size_t(dims.x) * dims.y * dims.z);
    for (float& v : values)
      v = 0.25f * float(step(random));
    const auto mesh = fieldMesh(dims, values, 0.5);
    ASSERT_TRUE(mesh);
    const Soup soup = soupOf(mesh->mesh);
    long euler = 0;
    ASSERT_TRUE(closedManifold(soup, &euler)) << "trial " << trial;
    // Points exactly at the iso value are outside; no vertex lands on a grid point.
    for (const auto& p : soup.points) {
      const glm::dvec3 off = glm::abs(p - glm::round(p));
      EXPECT_GT(off.x + off.y + off.z, 1e-4);
    }
  }
}

// The mask read in place and the same mask as a field of 0 and 1 give one mesh: the same points,
// the same triangles, the same half-edges.
TEST(FlyingEdges, MasksGiveWhatTheirFieldsGive) {
  std::mt19937 random(7);
  hp::VolumeGeometry grid;
  grid.dims = {14, 13, 12};
  grid.spacing = {0.8, 0.7, 2.5};
  for (const double density : {0.2, 0.5, 0.8}) {
    for (int trial = 0; trial < 4; ++trial) {
      const auto mask = randomMask(grid, density, random);
      std::vector<float> values(mask->voxels.size());
      for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = mask->voxels[i] ? 1.0f : 0.0f;
      for (const double iso : {0.5, 0.3, 0.7}) {
        SCOPED_TRACE(testing::Message() << "density " << density << " iso " << iso);
        const auto fromMask = maskMesh(*mask, iso);
        const auto fromField = fieldMesh(grid, values, iso);
        ASSERT_TRUE(fromMask && fromField);
        const Soup soup = soupOf(fromMask->mesh);
        long euler = 0;
        ASSERT_TRUE(closedManifold(soup, &euler));
        EXPECT_GT(signedVolume(soup), 0.0);
        expectSameAsAddFace(fromMask->mesh);
        expectSameMesh(fromMask->mesh, fromField->mesh);
      }
    }
  }
}

// Inside voxels on every face of the grid: the x faces take a padded copy, the others read zero
// rows; both must close.
TEST(FlyingEdges, MasksTouchingEachBorderClose) {
  hp::VolumeGeometry grid;
  grid.dims = {6, 5, 4};
  for (int axis = 0; axis < 3; ++axis) {
    for (const int side : {0, 1}) {
      auto mask = hp::LabelVolume::create(grid, std::uint8_t(0));
      glm::ivec3 at(2, 2, 2);
      at[axis] = side ? grid.dims[axis] - 1 : 0;
      mask->at(at.x, at.y, at.z) = 1;
      const auto mesh = maskMesh(*mask, 0.5);
      ASSERT_TRUE(mesh);
      const Soup soup = soupOf(mesh->mesh);
      long euler = 0;
      ASSERT_TRUE(closedManifold(soup, &euler)) << "axis " << axis << " side " << side;
      EXPECT_EQ(euler, 2);
      EXPECT_EQ(soup.points.size(), 6u);
      EXPECT_NEAR(signedVolume(soup), 1.0 / 6.0, 1e-9) << "an octahedron of half-diagonal 0.5";
    }
  }
}

// However many threads run it, the mesh is numbered the same.
TEST(FlyingEdges, OneThreadOrManyGiveTheSameMesh) {
  std::mt19937 random(3);
  hp::VolumeGeometry grid;
  grid.dims = {40, 30, 50};
  const auto mask = randomMask(grid, 0.5, random);
  const auto values = noise(grid.dims, 5);
  sg::ref_ptr<hp::SurfaceMesh> serialMask, serialField;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    serialMask = maskMesh(*mask, 0.5);
    serialField = fieldMesh(grid, values, 0.5);
  }
  const auto parallelMask = maskMesh(*mask, 0.5);
  const auto parallelField = fieldMesh(grid, values, 0.5);
  ASSERT_TRUE(serialMask && serialField && parallelMask && parallelField);
  expectSameMesh(serialMask->mesh, parallelMask->mesh);
  expectSameMesh(serialField->mesh, parallelField->mesh);
}

// A mirrored grid turns every triangle round, which the half-edges must follow: still outward.
TEST(FlyingEdges, MirroredGridsStayOutwardFacing) {
  hp::VolumeGeometry grid;
  grid.dims = {9, 8, 13};
  grid.spacing = {0.8, 0.7, 2.5};
  grid.direction = glm::dmat3(-1, 0, 0, 0, 1, 0, 0, 0, 1);
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const auto mesh = fieldMesh(grid, noise(grid.dims, seed), 0.5);
    ASSERT_TRUE(mesh);
    const Soup soup = soupOf(mesh->mesh);
    long euler = 0;
    ASSERT_TRUE(closedManifold(soup, &euler));
    EXPECT_GT(signedVolume(soup), 0.0);
    expectSameAsAddFace(mesh->mesh);
  }
}

// Two voxels meeting along an edge: at iso 0.5 the face-centre average (0.5) does not join them.
TEST(FlyingEdges, VoxelsMeetingAtAnEdgeStaySeparate) {
  const glm::ivec3 dims(2, 2, 1);
  const std::vector<float> values{1, 0, 0, 1};
  const auto apart = fieldMesh(dims, values, 0.5);
  ASSERT_TRUE(apart);
  long euler = 0;
  ASSERT_TRUE(closedManifold(soupOf(apart->mesh), &euler));
  EXPECT_EQ(euler, 4) << "two spheres";
  EXPECT_EQ(apart->mesh.n_vertices(), 12u);
  // Below the tie they join into one surface through the shared edge's neighbourhood.
  const auto joined = fieldMesh(dims, values, 0.4);
  ASSERT_TRUE(joined);
  ASSERT_TRUE(closedManifold(soupOf(joined->mesh), &euler));
  EXPECT_EQ(euler, 2) << "one sphere";
}

TEST(FlyingEdges, PointsFollowTheGeometryOfTheBox) {
  hp::VolumeGeometry grid;
  grid.dims = {20, 20, 20};
  grid.spacing = {0.5, 2.0, 3.0};
  grid.origin = {10.0, -5.0, 7.0};
  // One voxel at index (4, 5, 6) of the grid, given as a 1x1x1 box.
  std::string failure;
  const auto mesh = hp::FlyingEdges::extractField(
      grid, 0.5, {4, 5, 6}, {1, 1, 1},
      [] { return [](int, float* samples, std::ptrdiff_t) { samples[0] = 1.0f; }; }, failure);
  ASSERT_TRUE(mesh) << failure;
  ASSERT_EQ(mesh->mesh.n_vertices(), 6u);
  std::set<std::tuple<double, double, double>> expected;
  for (int a = 0; a < 3; ++a) {
    for (const double d : {-0.5, 0.5}) {
      glm::dvec3 ijk(4, 5, 6);
      ijk[a] += d;
      const glm::dvec3 p = grid.indexToPhysical(ijk);
      expected.emplace(p.x, p.y, p.z);
    }
  }
  for (auto v : mesh->mesh.vertices()) {
    const auto& p = mesh->mesh.point(v);
    EXPECT_TRUE(expected.count({p[0], p[1], p[2]})) << p[0] << " " << p[1] << " " << p[2];
  }
}

TEST(FlyingEdges, NothingInsideGivesAnEmptyMesh) {
  hp::VolumeGeometry grid;
  grid.dims = {5, 5, 5};
  const auto empty = hp::LabelVolume::create(grid, std::uint8_t(0));
  const auto mesh = maskMesh(*empty, 0.5);
  ASSERT_TRUE(mesh);
  EXPECT_EQ(mesh->mesh.n_faces(), 0u);
  EXPECT_EQ(mesh->mesh.n_vertices(), 0u);
}
