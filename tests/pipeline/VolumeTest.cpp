#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "pipeline/mesh/SurfaceMesh.h"
#include "pipeline/volume/Volume.h"

namespace hp = hes::pipeline;

namespace {

hp::VolumeGeometry obliqueGrid() {
  hp::VolumeGeometry g;
  g.dims = {4, 5, 6};
  g.spacing = {0.75, 0.75, 2.5};
  g.origin = {-100.0, 20.0, 300.0};
  g.direction = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0, 1, 1) / std::sqrt(2.0)));
  return g;
}

TEST(VolumeGeometry, IndexAndPhysicalAreInverse) {
  const auto g = obliqueGrid();
  const glm::dvec3 ijk(1.5, 2.0, 4.25);
  const glm::dvec3 back = g.physicalToIndex(g.indexToPhysical(ijk));
  EXPECT_NEAR(back.x, ijk.x, 1e-9);
  EXPECT_NEAR(back.y, ijk.y, 1e-9);
  EXPECT_NEAR(back.z, ijk.z, 1e-9);
  // One step along k moves the slice spacing along the third direction column.
  const glm::dvec3 step = g.indexToPhysical({0, 0, 1}) - g.indexToPhysical({0, 0, 0});
  EXPECT_NEAR(glm::length(step), 2.5, 1e-12);
}

TEST(VolumeGeometry, LinearIndexRunsIFastest) {
  const auto g = obliqueGrid();
  EXPECT_EQ(g.voxelCount(), 120u);
  EXPECT_EQ(g.index(1, 0, 0), 1u);
  EXPECT_EQ(g.index(0, 1, 0), 4u);
  EXPECT_EQ(g.index(0, 0, 1), 20u);
  EXPECT_TRUE(g.contains({3, 4, 5}));
  EXPECT_FALSE(g.contains({4, 0, 0}));
  EXPECT_FALSE(g.contains({0, -1, 0}));
}

TEST(VolumeGeometry, SameGridHasATolerance) {
  auto a = obliqueGrid();
  auto b = a;
  b.origin.x += 1e-4;
  EXPECT_TRUE(a.sameGrid(b));
  b.origin.x += 1.0;
  EXPECT_FALSE(a.sameGrid(b));
  b = a;
  b.dims.z = 7;
  EXPECT_FALSE(a.sameGrid(b));
}

TEST(Volume, HoldsOneValuePerVoxel) {
  auto v = hp::LabelVolume::create(obliqueGrid(), std::uint8_t(0));
  ASSERT_EQ(v->voxels.size(), 120u);
  v->at(3, 4, 5) = 1;
  EXPECT_EQ(v->voxels.back(), 1);
}

TEST(SurfaceMesh, IsAnOpenMeshTriangleMeshInDoublePrecision) {
  auto s = hp::SurfaceMesh::create();
  auto a = s->mesh.add_vertex({0, 0, 0});
  auto b = s->mesh.add_vertex({1, 0, 0});
  auto c = s->mesh.add_vertex({0, 1, 0.1});
  s->mesh.add_face(a, b, c);
  EXPECT_EQ(s->mesh.n_faces(), 1u);
  EXPECT_DOUBLE_EQ(s->mesh.point(c)[2], 0.1);
}

}  // namespace
