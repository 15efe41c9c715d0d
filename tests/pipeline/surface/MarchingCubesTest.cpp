#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "MarchingCubes.h"

namespace hp = hes::pipeline;

namespace {

// Checks a triangle list for a closed, consistently oriented 2-manifold without OpenMesh: every
// directed edge once with its reverse once, and around every vertex one cycle of triangles.
// Returns V - E + F, or a failure.
::testing::AssertionResult closedManifold(const hp::IndexedTriangles& soup, long* euler) {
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

hp::IndexedTriangles extractValues(const glm::ivec3& dims, const std::vector<float>& values,
                                   double iso) {
  hp::VolumeGeometry grid;
  grid.dims = dims;
  const hp::MarchingCubes mc(grid, iso);
  return mc.extract({0, 0, 0}, dims, [&](int k, float* samples, std::ptrdiff_t stride) {
    for (int j = 0; j < dims.y; ++j) {
      for (int i = 0; i < dims.x; ++i) {
        samples[j * stride + i] = values[(std::size_t(k) * dims.y + j) * dims.x + i];
      }
    }
  });
}

double signedVolume(const hp::IndexedTriangles& soup) {
  double v = 0.0;
  for (const auto& t : soup.triangles) {
    v += glm::dot(soup.points[t[0]], glm::cross(soup.points[t[1]], soup.points[t[2]])) / 6.0;
  }
  return v;
}

}  // namespace

// Noise puts every case and every ambiguous face, joined or not, into one volume.
TEST(MarchingCubes, RandomFieldsGiveClosedManifolds) {
  std::mt19937 random(1234);
  const glm::ivec3 dims(11, 9, 10);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<float> values(std::size_t(dims.x) * dims.y * dims.z);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    for (float& v : values)
      v = uniform(random);
    const auto soup = extractValues(dims, values, 0.5);
    ASSERT_FALSE(soup.triangles.empty());
    long euler = 0;
    ASSERT_TRUE(closedManifold(soup, &euler)) << "trial " << trial;
    EXPECT_EQ(euler % 2, 0);
    EXPECT_GT(signedVolume(soup), 0.0);
  }
}

// Values on a coarse ladder hit the iso value and the face-centre tie exactly.
TEST(MarchingCubes, TiesAtTheIsoValueStayManifold) {
  std::mt19937 random(99);
  const glm::ivec3 dims(12, 12, 12);
  std::uniform_int_distribution<int> step(0, 4);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<float> values(std::size_t(dims.x) * dims.y * dims.z);
    for (float& v : values)
      v = 0.25f * float(step(random));
    const auto soup = extractValues(dims, values, 0.5);
    long euler = 0;
    ASSERT_TRUE(closedManifold(soup, &euler)) << "trial " << trial;
    // Points exactly at the iso value are outside; no vertex lands on a grid point.
    for (const auto& p : soup.points) {
      const glm::dvec3 off = glm::abs(p - glm::round(p));
      EXPECT_GT(off.x + off.y + off.z, 1e-4);
    }
  }
}

TEST(MarchingCubes, RandomBinaryMasksGiveClosedManifolds) {
  std::mt19937 random(7);
  const glm::ivec3 dims(14, 13, 12);
  for (const double density : {0.2, 0.5, 0.8}) {
    std::bernoulli_distribution in(density);
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<float> values(std::size_t(dims.x) * dims.y * dims.z);
      for (float& v : values)
        v = in(random) ? 1.0f : 0.0f;
      for (const double iso : {0.5, 0.3, 0.7}) {
        const auto soup = extractValues(dims, values, iso);
        long euler = 0;
        ASSERT_TRUE(closedManifold(soup, &euler)) << "density " << density << " iso " << iso;
        EXPECT_GT(signedVolume(soup), 0.0);
      }
    }
  }
}

// Two voxels meeting along an edge: at iso 0.5 the face-centre average (0.5) does not join them.
TEST(MarchingCubes, VoxelsMeetingAtAnEdgeStaySeparate) {
  const glm::ivec3 dims(2, 2, 1);
  const std::vector<float> values{1, 0, 0, 1};
  const auto soup = extractValues(dims, values, 0.5);
  long euler = 0;
  ASSERT_TRUE(closedManifold(soup, &euler));
  EXPECT_EQ(euler, 4) << "two spheres";
  EXPECT_EQ(soup.points.size(), 12u);
  // Below the tie they join into one surface through the shared edge's neighbourhood.
  const auto joined = extractValues(dims, values, 0.4);
  ASSERT_TRUE(closedManifold(joined, &euler));
  EXPECT_EQ(euler, 2) << "one sphere";
}

TEST(MarchingCubes, PointsFollowTheGeometryOfTheBox) {
  hp::VolumeGeometry grid;
  grid.dims = {20, 20, 20};
  grid.spacing = {0.5, 2.0, 3.0};
  grid.origin = {10.0, -5.0, 7.0};
  const hp::MarchingCubes mc(grid, 0.5);
  // One voxel at index (4, 5, 6) of the grid, given as a 1x1x1 box.
  const auto soup = mc.extract({4, 5, 6}, {1, 1, 1},
                               [](int, float* samples, std::ptrdiff_t) { samples[0] = 1.0f; });
  ASSERT_EQ(soup.points.size(), 6u);
  std::set<std::tuple<double, double, double>> expected;
  for (int a = 0; a < 3; ++a) {
    for (const double d : {-0.5, 0.5}) {
      glm::dvec3 ijk(4, 5, 6);
      ijk[a] += d;
      const glm::dvec3 p = grid.indexToPhysical(ijk);
      expected.emplace(p.x, p.y, p.z);
    }
  }
  for (const auto& p : soup.points) {
    EXPECT_TRUE(expected.count({p.x, p.y, p.z})) << p.x << " " << p.y << " " << p.z;
  }
}
