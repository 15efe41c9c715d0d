#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "SurfaceExtraction.h"
#include "TestShapes.h"

namespace hp = hes::pipeline;
using hes_test::measure;
using hes_test::voxelise;

namespace {

constexpr double kPi = std::numbers::pi;

hp::VolumeGeometry grid(glm::ivec3 dims, glm::dvec3 spacing) {
  hp::VolumeGeometry g;
  g.dims = dims;
  g.spacing = spacing;
  g.origin = {-40.0, 12.5, 300.0};
  return g;
}

// The grid's centre in mm, nudged off the voxel lattice so that no symmetry flatters the result.
glm::dvec3 centre(const hp::VolumeGeometry& g) {
  return g.indexToPhysical(glm::dvec3(g.dims - 1) * 0.5 + glm::dvec3(0.31, 0.17, 0.23));
}

sg::ref_ptr<hp::SurfaceMesh> extract(const hp::LabelVolume& mask, const hp::SurfaceOptions& o) {
  auto result = hp::extractSurface(mask, o);
  if (auto* d = std::get_if<sg::Diagnostic>(&result)) {
    ADD_FAILURE() << d->format();
    return nullptr;
  }
  return std::get<sg::ref_ptr<hp::SurfaceMesh>>(result);
}

std::string failure(const hp::LabelVolume& mask, const hp::SurfaceOptions& o) {
  auto result = hp::extractSurface(mask, o);
  if (auto* d = std::get_if<sg::Diagnostic>(&result)) return d->format();
  return "no error";
}

void expectClosedManifold(const hes_test::MeshStats& s, long euler) {
  EXPECT_EQ(s.boundaryEdges, 0u);
  EXPECT_EQ(s.nonManifoldVertices, 0u);
  EXPECT_EQ(2 * s.edges, 3 * s.faces) << "every edge between exactly two triangles";
  EXPECT_EQ(s.euler(), euler);
  EXPECT_EQ(s.degenerateFaces, 0u);
  EXPECT_GT(s.signedVolume, 0.0) << "triangles face outward";
}

// The setup the accuracy tests document: blur by about one voxel (sigma = the mean spacing in mm)
// and follow the 0.47 level. Unsmoothed, the terraces overstate the area by 8%; smoothed, the 0.5
// level of a blurred convex shape moves inward by about sigma^2 times its mean curvature (-0.8% of
// the volume of a sphere of 20 voxels, -1.6% for a torus tube of 8, -3.3% for a sphere of 10), and
// a level a little below 0.5 moves it back out by 0.03 * sqrt(2 pi) sigma. With 0.47 every shape
// here lands within 1.2% in area and volume (0.5 would fail the small sphere).
hp::SurfaceOptions smoothed(const hp::VolumeGeometry& g) {
  hp::SurfaceOptions o;
  o.smoothingSigmaMm = (g.spacing.x + g.spacing.y + g.spacing.z) / 3.0;
  o.isoValue = 0.47;
  return o;
}

void expectSphere(const hp::VolumeGeometry& g, double radiusMm) {
  const glm::dvec3 c = centre(g);
  const auto mask =
      voxelise(g, [&](const glm::dvec3& p) { return glm::length(p - c) <= radiusMm; });
  const auto surface = extract(*mask, smoothed(g));
  ASSERT_TRUE(surface);
  const auto s = measure(surface->mesh);
  expectClosedManifold(s, 2);
  const double area = 4.0 * kPi * radiusMm * radiusMm;
  const double volume = 4.0 / 3.0 * kPi * radiusMm * radiusMm * radiusMm;
  EXPECT_NEAR(s.area / area, 1.0, 0.02);
  EXPECT_NEAR(s.signedVolume / volume, 1.0, 0.02);
  std::printf("sphere r=%.1f mm: area %.4f, volume %.4f of analytic, %zu triangles\n", radiusMm,
              s.area / area, s.signedVolume / volume, s.faces);
}

void expectTorus(const hp::VolumeGeometry& g, double major, double minor) {
  const glm::dvec3 c = centre(g);
  const auto mask = voxelise(g, [&](const glm::dvec3& p) {
    const glm::dvec3 d = p - c;
    const double ring = std::hypot(d.x, d.y) - major;
    return ring * ring + d.z * d.z <= minor * minor;
  });
  const auto surface = extract(*mask, smoothed(g));
  ASSERT_TRUE(surface);
  const auto s = measure(surface->mesh);
  expectClosedManifold(s, 0);
  const double area = 4.0 * kPi * kPi * major * minor;
  const double volume = 2.0 * kPi * kPi * major * minor * minor;
  EXPECT_NEAR(s.area / area, 1.0, 0.02);
  EXPECT_NEAR(s.signedVolume / volume, 1.0, 0.02);
  std::printf("torus R=%.1f r=%.1f mm: area %.4f, volume %.4f of analytic, %zu triangles\n", major,
              minor, s.area / area, s.signedVolume / volume, s.faces);
}

}  // namespace

TEST(SurfaceExtraction, SmoothedSphereMatchesAreaAndVolume) {
  expectSphere(grid({48, 48, 48}, {1.0, 1.0, 1.0}), 20.0);
}

TEST(SurfaceExtraction, SmoothedSphereOnAnisotropicGridMatchesAreaAndVolume) {
  expectSphere(grid({56, 56, 24}, {0.8, 0.8, 2.0}), 19.0);
}

TEST(SurfaceExtraction, SmoothedSmallSphereMatchesAreaAndVolume) {
  expectSphere(grid({30, 30, 30}, {1.0, 1.0, 1.0}), 10.0);
}

TEST(SurfaceExtraction, SmoothedTorusMatchesAreaAndVolume) {
  expectTorus(grid({64, 64, 26}, {1.0, 1.0, 1.0}), 20.0, 8.0);
}

TEST(SurfaceExtraction, SmoothedTorusOnAnisotropicGridMatchesAreaAndVolume) {
  expectTorus(grid({80, 80, 20}, {0.8, 0.8, 1.6}), 20.0, 9.0);
}

TEST(SurfaceExtraction, SmoothedThinTorusMatchesAreaAndVolume) {
  expectTorus(grid({64, 64, 20}, {1.0, 1.0, 1.0}), 20.0, 5.0);
}

// Without smoothing the terraced surface of a binary mask overstates the area (every vertex sits
// at a voxel edge's midpoint); the volume stays close.
TEST(SurfaceExtraction, BinarySphereIsClosedButItsAreaIsBiased) {
  const auto g = grid({48, 48, 48}, {1.0, 1.0, 1.0});
  const glm::dvec3 c = centre(g);
  const auto mask = voxelise(g, [&](const glm::dvec3& p) { return glm::length(p - c) <= 20.0; });
  const auto surface = extract(*mask, {});
  ASSERT_TRUE(surface);
  const auto s = measure(surface->mesh);
  expectClosedManifold(s, 2);
  const double area = 4.0 * kPi * 400.0, volume = 4.0 / 3.0 * kPi * 8000.0;
  EXPECT_GT(s.area / area, 1.03);
  EXPECT_NEAR(s.signedVolume / volume, 1.0, 0.03);
  std::printf("binary sphere r=20: area %.4f, volume %.4f of analytic\n", s.area / area,
              s.signedVolume / volume);
}

TEST(SurfaceExtraction, AMaskFillingTheGridIsClosedAtTheBorder) {
  const auto g = grid({5, 6, 7}, {1.0, 2.0, 3.0});
  auto mask = hp::LabelVolume::create(g, std::uint8_t(1));
  for (const double sigma : {0.0, 1.0}) {
    hp::SurfaceOptions o;
    o.smoothingSigmaMm = sigma;
    const auto surface = extract(*mask, o);
    ASSERT_TRUE(surface);
    const auto s = measure(surface->mesh);
    expectClosedManifold(s, 2);
    // At most the block of voxels, [-0.5, n - 0.5] along each axis.
    EXPECT_LT(s.signedVolume, 5.0 * 12.0 * 21.0);
    EXPECT_GT(s.signedVolume, 0.5 * 5.0 * 12.0 * 21.0);
  }
}

TEST(SurfaceExtraction, AShapeCutByTheBorderIsClosed) {
  const auto g = grid({30, 30, 30}, {1.0, 1.0, 1.0});
  const glm::dvec3 c = g.indexToPhysical({0.0, 15.0, 29.0});
  const auto mask = voxelise(g, [&](const glm::dvec3& p) { return glm::length(p - c) <= 10.0; });
  const auto surface = extract(*mask, smoothed(g));
  ASSERT_TRUE(surface);
  expectClosedManifold(measure(surface->mesh), 2);
}

TEST(SurfaceExtraction, AnEmptyMaskIsAnError) {
  const auto mask = hp::LabelVolume::create(grid({8, 8, 8}, {1, 1, 1}), std::uint8_t(0));
  EXPECT_EQ(failure(*mask, {}), "surface: no voxels in the mask");
}

TEST(SurfaceExtraction, BadInputsAreErrors) {
  auto mask = hp::LabelVolume::create(grid({4, 4, 4}, {1, 1, 1}), std::uint8_t(1));
  for (const double iso : {0.0, 1.0, -1.0, std::nan("")}) {
    hp::SurfaceOptions o;
    o.isoValue = iso;
    EXPECT_NE(failure(*mask, o).find("iso value"), std::string::npos) << iso;
  }
  hp::SurfaceOptions negative;
  negative.smoothingSigmaMm = -1.0;
  EXPECT_NE(failure(*mask, negative).find("sigma"), std::string::npos);
  hp::SurfaceOptions huge;
  huge.smoothingSigmaMm = 40.0;
  EXPECT_NE(failure(*mask, huge).find("more than 32 voxels"), std::string::npos);
  auto flat = mask;
  flat->geometry.spacing.z = 0.0;
  EXPECT_NE(failure(*flat, {}).find("spacing"), std::string::npos);
  flat->geometry.spacing.z = 1.0;
  flat->geometry.direction[2] = flat->geometry.direction[1];
  EXPECT_NE(failure(*flat, {}).find("singular"), std::string::npos);
  auto truncated = hp::LabelVolume::create(grid({4, 4, 4}, {1, 1, 1}), std::uint8_t(1));
  truncated->voxels.resize(10);
  EXPECT_NE(failure(*truncated, {}).find("holds 10 voxels"), std::string::npos);
}

TEST(SurfaceExtraction, AMaskTooThinForTheBlurIsAnError) {
  auto mask = hp::LabelVolume::create(grid({9, 9, 9}, {1, 1, 1}), std::uint8_t(0));
  mask->at(4, 4, 4) = 1;
  hp::SurfaceOptions o;
  o.smoothingSigmaMm = 2.0;
  EXPECT_NE(failure(*mask, o).find("too thin"), std::string::npos);
}

// One voxel: an octahedron through the midpoints of its six neighbour edges, in patient mm
// through an oblique direction, with and without a mirror in the direction matrix.
TEST(SurfaceExtraction, OneVoxelOnAnObliqueGridLandsInPatientMillimetres) {
  for (const bool mirrored : {false, true}) {
    hp::VolumeGeometry g = grid({5, 6, 7}, {0.7, 0.9, 2.5});
    g.direction =
        glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.6, glm::normalize(glm::dvec3(1, 2, 3))));
    if (mirrored) g.direction[1] = -g.direction[1];
    auto mask = hp::LabelVolume::create(g, std::uint8_t(0));
    mask->at(2, 3, 4) = 1;
    const auto surface = extract(*mask, {});
    ASSERT_TRUE(surface);
    const auto s = measure(surface->mesh);
    expectClosedManifold(s, 2);
    EXPECT_EQ(s.vertices, 6u);
    EXPECT_EQ(s.faces, 8u);
    // |x| + |y| + |z| <= 1/2 in voxel units holds 1/6 of a voxel.
    EXPECT_NEAR(s.signedVolume, 0.7 * 0.9 * 2.5 / 6.0, 1e-9);
    for (auto v : surface->mesh.vertices()) {
      const auto p = surface->mesh.point(v);
      double best = 1e9;
      for (int a = 0; a < 3; ++a) {
        for (const double d : {-0.5, 0.5}) {
          glm::dvec3 ijk(2, 3, 4);
          ijk[a] += d;
          best = std::min(best, glm::length(g.indexToPhysical(ijk) - glm::dvec3(p[0], p[1], p[2])));
        }
      }
      EXPECT_LT(best, 1e-9);
    }
  }
}

TEST(SurfaceExtraction, OneVoxelGridGivesAClosedSurface) {
  auto mask = hp::LabelVolume::create(grid({1, 1, 1}, {1, 1, 1}), std::uint8_t(7));
  const auto surface = extract(*mask, {});
  ASSERT_TRUE(surface);
  const auto s = measure(surface->mesh);
  expectClosedManifold(s, 2);
  EXPECT_EQ(s.faces, 8u);
}

// An oblique, mirrored grid moves and turns the surface but keeps its measures and outward faces.
TEST(SurfaceExtraction, ObliqueSmoothedSphereKeepsItsMeasures) {
  hp::VolumeGeometry g = grid({40, 40, 40}, {1.0, 1.0, 1.0});
  g.direction = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(glm::dvec3(3, 1, 2))));
  g.direction[0] = -g.direction[0];
  const glm::dvec3 c = centre(g);
  const auto mask = voxelise(g, [&](const glm::dvec3& p) { return glm::length(p - c) <= 15.0; });
  const auto surface = extract(*mask, smoothed(g));
  ASSERT_TRUE(surface);
  const auto s = measure(surface->mesh);
  expectClosedManifold(s, 2);
  EXPECT_NEAR(s.signedVolume / (4.0 / 3.0 * kPi * 3375.0), 1.0, 0.02);
  // The centroid of the surface's points is the sphere's centre in patient mm.
  glm::dvec3 mean(0.0);
  for (auto v : surface->mesh.vertices()) {
    const auto p = surface->mesh.point(v);
    mean += glm::dvec3(p[0], p[1], p[2]);
  }
  mean /= double(s.vertices);
  EXPECT_LT(glm::length(mean - c), 0.1);
}

// Several pieces: each closed, the Euler characteristic adds up (two spheres and a torus: 4).
TEST(SurfaceExtraction, SeparatePiecesAreEachClosed) {
  const auto g = grid({60, 30, 30}, {1.0, 1.0, 1.0});
  const glm::dvec3 a = g.indexToPhysical({10, 15, 15}), b = g.indexToPhysical({27, 15, 15});
  const glm::dvec3 t = g.indexToPhysical({45, 15, 15});
  const auto mask = voxelise(g, [&](const glm::dvec3& p) {
    const glm::dvec3 d = p - t;
    const double ring = std::hypot(d.x, d.y) - 8.0;
    return glm::length(p - a) <= 6.0 || glm::length(p - b) <= 4.0 || ring * ring + d.z * d.z <= 9.0;
  });
  const auto surface = extract(*mask, smoothed(g));
  ASSERT_TRUE(surface);
  expectClosedManifold(measure(surface->mesh), 4);
}
