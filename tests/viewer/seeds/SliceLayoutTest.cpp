// The seed-picking layout: every voxel of every pane's slice round-trips through pixelOf and
// pick, on odd sizes, anisotropic spacing, flipped and permuted directions; the panes sit where
// ITK-SNAP puts them; slices keep their physical aspect and radiological orientation; and the
// cameras the view draws with put each voxel centre exactly at pixelOf.

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "seeds/SliceLayout.h"

namespace {

using hes::pipeline::VolumeGeometry;
using hes::seeds::kSliceAxes;
using hes::seeds::normalIndexAxis;
using hes::seeds::SliceAxis;
using hes::seeds::SliceLayout;
using hes::seeds::SlicePick;

VolumeGeometry geometry(glm::ivec3 dims, glm::dvec3 spacing, glm::dmat3 direction) {
  VolumeGeometry g;
  g.dims = dims;
  g.spacing = spacing;
  g.direction = direction;
  g.origin = {12.5, -40.0, 7.0};
  return g;
}

struct Case {
  const char* name;
  VolumeGeometry geometry;
  glm::ivec2 window;
};

std::vector<Case> cases() {
  const glm::dmat3 identity(1.0);
  glm::dmat3 flipped(1.0);
  flipped[0] = {-1.0, 0.0, 0.0};  // i runs to the patient's right
  flipped[2] = {0.0, 0.0, -1.0};  // k runs down
  glm::dmat3 permuted(0.0);       // i along y (posterior), j along x (left), k up
  permuted[0] = {0.0, 1.0, 0.0};
  permuted[1] = {1.0, 0.0, 0.0};
  permuted[2] = {0.0, 0.0, 1.0};
  glm::dmat3 flippedJ(1.0);
  flippedJ[1] = {0.0, -1.0, 0.0};  // j runs anterior
  return {
      {"identity", geometry({9, 9, 9}, glm::dvec3(1.0), identity), {800, 600}},
      {"odd anisotropic", geometry({23, 17, 7}, {0.7, 0.9, 3.1}, identity), {1001, 777}},
      {"flipped", geometry({15, 11, 5}, {1.25, 1.25, 7.7}, flipped), {641, 479}},
      {"permuted", geometry({13, 19, 6}, {0.8, 1.3, 2.5}, permuted), {923, 701}},
      {"flipped j, tiny window", geometry({31, 29, 3}, {1.0, 1.0, 5.0}, flippedJ), {203, 151}},
  };
}

TEST(SliceLayoutTest, PickOfPixelOfIsEveryVoxelOnEveryPane) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const glm::ivec3 slices = c.geometry.dims / 3;
    SliceLayout layout(c.geometry, slices, c.window.x, c.window.y);
    for (SliceAxis axis : kSliceAxes) {
      const int n = normalIndexAxis(axis);
      const int a = n == 0 ? 1 : 0;
      const int b = n == 2 ? 1 : 2;
      for (int p = 0; p < c.geometry.dims[a]; ++p)
        for (int q = 0; q < c.geometry.dims[b]; ++q) {
          glm::ivec3 v(0);
          v[n] = slices[n];
          v[a] = p;
          v[b] = q;
          const glm::dvec2 px = layout.pixelOf(axis, v);
          const auto pick = layout.pick(px.x, px.y);
          ASSERT_TRUE(pick) << "voxel " << v.x << "," << v.y << "," << v.z;
          ASSERT_EQ(*pick, (SlicePick{axis, v}));
          // Anywhere inside the voxel's square picks it too.
          const hes::seeds::PixelRect image = layout.imageRect(axis);
          const glm::dvec2 voxel = image.size / glm::dvec2(layout.orientation(axis).size);
          const auto corner = layout.pick(px.x - 0.45 * voxel.x, px.y + 0.45 * voxel.y);
          ASSERT_TRUE(corner);
          ASSERT_EQ(corner->voxel, v);
        }
    }
  }
}

TEST(SliceLayoutTest, PanesAreItkSnapsFourAndTileTheWindow) {
  SliceLayout layout(cases()[1].geometry, {5, 5, 3}, 1001, 777);
  const auto axial = layout.paneRect(SliceAxis::Axial);
  const auto sagittal = layout.paneRect(SliceAxis::Sagittal);
  const auto coronal = layout.paneRect(SliceAxis::Coronal);
  const auto threeD = layout.paneRect3d();
  EXPECT_EQ(axial.topLeft, glm::dvec2(0.0));
  EXPECT_GT(sagittal.topLeft.x, axial.topLeft.x);
  EXPECT_EQ(sagittal.topLeft.y, 0.0);
  EXPECT_EQ(coronal.topLeft.x, 0.0);
  EXPECT_GT(coronal.topLeft.y, 0.0);
  EXPECT_EQ(threeD.topLeft, glm::dvec2(sagittal.topLeft.x, coronal.topLeft.y));
  EXPECT_EQ(threeD.topLeft.x + threeD.size.x, 1001.0);
  EXPECT_EQ(threeD.topLeft.y + threeD.size.y, 777.0);
  EXPECT_EQ(axial.size.x + SliceLayout::kGap + sagittal.size.x, 1001.0);
  // GL viewports are the same rectangles with the origin at the bottom.
  for (SliceAxis axis : kSliceAxes) {
    const glm::ivec4 vp = layout.viewport(axis);
    const auto r = layout.paneRect(axis);
    EXPECT_EQ(vp.x, int(r.topLeft.x));
    EXPECT_EQ(vp.y, 777 - int(r.topLeft.y + r.size.y));
    EXPECT_EQ(glm::dvec2(vp.z, vp.w), r.size);
  }
  EXPECT_TRUE(layout.in3dPane(900, 700));
  EXPECT_FALSE(layout.paneAt(900, 700));
  EXPECT_EQ(layout.paneAt(10, 10), SliceAxis::Axial);
  EXPECT_EQ(layout.paneAt(990, 10), SliceAxis::Sagittal);
  EXPECT_EQ(layout.paneAt(10, 770), SliceAxis::Coronal);
  EXPECT_FALSE(layout.pick(1.0, 1.0));  // in the margin, off the image
}

TEST(SliceLayoutTest, SlicesKeepTheirPhysicalAspect) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    SliceLayout layout(c.geometry, c.geometry.dims / 2, c.window.x, c.window.y);
    for (SliceAxis axis : kSliceAxes) {
      const auto& o = layout.orientation(axis);
      const auto image = layout.imageRect(axis);
      const glm::dvec2 mm = glm::dvec2(o.size) * o.spacing;
      EXPECT_NEAR(image.size.x / image.size.y, mm.x / mm.y, 1e-9);
      const auto pane = layout.paneRect(axis);
      EXPECT_GE(image.topLeft.x, pane.topLeft.x);
      EXPECT_GE(image.topLeft.y, pane.topLeft.y);
      EXPECT_LE(image.topLeft.x + image.size.x, pane.topLeft.x + pane.size.x + 1e-9);
      EXPECT_LE(image.topLeft.y + image.size.y, pane.topLeft.y + pane.size.y + 1e-9);
    }
  }
}

// Screen x/y of the patient direction `lps` (one mm) from a voxel on the pane's slice.
glm::dvec2 screenStep(const SliceLayout& layout, SliceAxis axis, const glm::dvec3& lps) {
  const VolumeGeometry& g = layout.geometry();
  glm::ivec3 v = layout.slices();
  const glm::dvec3 p = g.indexToPhysical(glm::dvec3(v));
  const glm::dvec3 q = g.physicalToIndex(p + lps * 4.0 * glm::length(g.spacing));
  glm::ivec3 w = glm::ivec3(glm::round(q));
  w[normalIndexAxis(axis)] = v[normalIndexAxis(axis)];
  return layout.pixelOf(axis, w) - layout.pixelOf(axis, v);
}

TEST(SliceLayoutTest, RadiologicalOrientationWhateverTheDirectionMatrix) {
  const glm::dvec3 left(1, 0, 0), anterior(0, -1, 0), superior(0, 0, 1), posterior(0, 1, 0);
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    SliceLayout layout(c.geometry, c.geometry.dims / 2, c.window.x, c.window.y);
    // Axial: patient left on screen right, anterior up (y down on screen).
    const auto& ao = layout.orientation(SliceAxis::Axial);
    if (ao.horizontal != 2 && ao.vertical != 2) {
      EXPECT_GT(screenStep(layout, SliceAxis::Axial, left).x, 0.0);
      EXPECT_LT(screenStep(layout, SliceAxis::Axial, anterior).y, 0.0);
    }
    if (c.geometry.dims.z > 2) {
      // Coronal and sagittal: superior up; coronal left on the right, sagittal anterior left.
      const auto& co = layout.orientation(SliceAxis::Coronal);
      if (c.geometry.direction[co.horizontal].x != 0.0) {
        EXPECT_GT(screenStep(layout, SliceAxis::Coronal, left).x, 0.0);
      }
      EXPECT_LT(screenStep(layout, SliceAxis::Coronal, superior).y, 0.0);
      EXPECT_LT(screenStep(layout, SliceAxis::Sagittal, superior).y, 0.0);
      const auto& so = layout.orientation(SliceAxis::Sagittal);
      if (c.geometry.direction[so.horizontal].y != 0.0) {
        EXPECT_GT(screenStep(layout, SliceAxis::Sagittal, posterior).x, 0.0);
      }
    }
  }
  SliceLayout identity(cases()[0].geometry, {4, 4, 4}, 800, 600);
  EXPECT_EQ(hes::seeds::patientLetter(identity.orientation(SliceAxis::Axial).screenRight), 'L');
  EXPECT_EQ(hes::seeds::patientLetter(identity.orientation(SliceAxis::Axial).screenUp), 'A');
  EXPECT_EQ(hes::seeds::patientLetter(identity.orientation(SliceAxis::Coronal).screenUp), 'S');
  EXPECT_EQ(hes::seeds::patientLetter(identity.orientation(SliceAxis::Sagittal).screenRight), 'P');
}

TEST(SliceLayoutTest, CamerasDrawEachVoxelCentreAtPixelOf) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    SliceLayout layout(c.geometry, c.geometry.dims / 2, c.window.x, c.window.y);
    for (SliceAxis axis : kSliceAxes) {
      const glm::dmat4 mvp = layout.projectionMatrix(axis) * layout.viewMatrix(axis);
      const glm::ivec4 vp = layout.viewport(axis);
      for (glm::ivec3 v : {glm::ivec3(0), c.geometry.dims - 1, c.geometry.dims / 3}) {
        v[normalIndexAxis(axis)] = layout.slice(axis);
        const glm::dvec4 clip = mvp * glm::dvec4(c.geometry.indexToPhysical(glm::dvec3(v)), 1.0);
        ASSERT_NEAR(clip.w, 1.0, 1e-12);
        ASSERT_LT(std::abs(clip.z), 1.0);  // inside the depth range
        const double x = vp.x + (clip.x + 1.0) * 0.5 * vp.z;
        const double yUp = vp.y + (clip.y + 1.0) * 0.5 * vp.w;
        const glm::dvec2 expected = layout.pixelOf(axis, v);
        EXPECT_NEAR(x, expected.x, 1e-6);
        EXPECT_NEAR(double(c.window.y) - yUp, expected.y, 1e-6);
      }
    }
  }
}

TEST(SliceLayoutTest, SlicesAreClampedIntoTheVolume) {
  SliceLayout layout(cases()[1].geometry, {-5, 100, 3}, 640, 480);
  EXPECT_EQ(layout.slices(), glm::ivec3(0, 16, 3));
}

}  // namespace
