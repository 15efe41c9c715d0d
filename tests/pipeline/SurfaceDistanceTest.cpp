#include <gtest/gtest.h>

#include "pipeline/mesh/SurfaceDistance.h"

namespace hp = hes::pipeline;

namespace {

// An axis-aligned cube of half-width h about the origin, twelve outward triangles.
hp::TriMesh cube(double h) {
  hp::TriMesh m;
  std::vector<hp::TriMesh::VertexHandle> v;
  for (int i = 0; i < 8; ++i)
    v.push_back(m.add_vertex({i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h}));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.add_face(v[q[0]], v[q[1]], v[q[2]]);
    m.add_face(v[q[0]], v[q[2]], v[q[3]]);
  }
  return m;
}

}  // namespace

TEST(SurfaceDistance, IsZeroToItselfAndTheGapBetweenNestedCubes) {
  const auto inner = cube(1.0), outer = cube(2.0);
  const auto same = hp::surfaceDistance(inner, inner);
  EXPECT_NEAR(same.mean, 0.0, 1e-12);
  EXPECT_NEAR(same.max, 0.0, 1e-12);
  // Every inner triangle's centroid lies on a face 1 mm inside the outer one.
  const auto in = hp::surfaceDistance(inner, outer);
  EXPECT_NEAR(in.mean, 1.0, 1e-9);
  EXPECT_NEAR(in.p95, 1.0, 1e-9);
  EXPECT_NEAR(in.max, 1.0, 1e-9);
  // The outer triangles' centroids (at two thirds of the half-width) face the inner faces too.
  const auto out = hp::surfaceDistance(outer, inner);
  EXPECT_NEAR(out.mean, 1.0, 1e-9);
  // Moved 10 mm along x, the cubes overlap no more: the nearest inner point is a face 7 mm off
  // for the far side, so the mean grows well past the gap.
  auto moved = inner;
  for (auto v : moved.vertices())
    moved.set_point(v, moved.point(v) + hp::TriMesh::Point(10, 0, 0));
  const auto apart = hp::surfaceDistance(outer, moved);
  EXPECT_GT(apart.mean, 5.0);
  EXPECT_LE(apart.p95, apart.max);
  EXPECT_NEAR(apart.max, std::sqrt(11.0 * 11.0 + 2.0 * (1.0 / 3.0) * (1.0 / 3.0)), 1.0);
}

TEST(SurfaceDistance, EnclosedVolumeOfACube) {
  EXPECT_NEAR(hp::enclosedVolumeMl(cube(5.0)), 1.0, 1e-12);  // 10 mm side: 1000 mm3
  EXPECT_NEAR(hp::enclosedVolumeMl(hp::TriMesh()), 0.0, 1e-12);
}
