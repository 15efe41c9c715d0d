#pragma once

#include <array>
#include <glm/glm.hpp>
#include <optional>

#include "pipeline/volume/VolumeGeometry.h"
#include "seeds/SliceOrientation.h"

namespace hes::seeds {

// A click on a 2D pane: which pane, and the voxel under it on that pane's current slice.
struct SlicePick {
  SliceAxis axis = SliceAxis::Axial;
  glm::ivec3 voxel{0};
  bool operator==(const SlicePick&) const = default;
};

// A rectangle in window pixels, y down (where a slice's image lands in its pane).
struct PixelRect {
  glm::dvec2 topLeft{0.0};
  glm::dvec2 size{0.0};
  bool contains(double x, double y) const {
    return x >= topLeft.x && y >= topLeft.y && x < topLeft.x + size.x && y < topLeft.y + size.y;
  }
};

// The four panes of ITK-SNAP's layout: axial top-left, sagittal top-right, coronal bottom-left,
// the 3D pane bottom-right. Each slice is fitted, centred, into its pane with its physical
// aspect (a voxel is spacing mm wide on screen at one scale per pane) and a margin for the
// orientation letters. No GL: pick() and pixelOf() are the exact inverse of each other and of
// what SeedPickingView draws (it uses viewMatrix and projectionMatrix from here).
class SliceLayout {
 public:
  static constexpr int kGap = 2;           // pixels between panes
  static constexpr double kMargin = 18.0;  // pixels around a slice's image inside its pane

  SliceLayout() = default;
  SliceLayout(const pipeline::VolumeGeometry& geometry, glm::ivec3 slices, int width, int height);

  void resize(int width, int height);
  // Current slice index per index axis (i of sagittal, j of coronal, k of axial), clamped.
  void setSlices(glm::ivec3 slices);
  glm::ivec3 slices() const { return slices_; }
  int slice(SliceAxis axis) const { return slices_[normalIndexAxis(axis)]; }
  glm::ivec2 windowSize() const { return size_; }
  const pipeline::VolumeGeometry& geometry() const { return geometry_; }
  const SliceOrientation& orientation(SliceAxis axis) const { return orientations_[int(axis)]; }

  // GL viewports (x, y, width, height; origin bottom-left).
  glm::ivec4 viewport(SliceAxis axis) const;
  glm::ivec4 viewport3d() const;
  // The same panes in window pixels, y down.
  PixelRect paneRect(SliceAxis axis) const;
  PixelRect paneRect3d() const;
  // Where the slice's image lands (window pixels, y down).
  PixelRect imageRect(SliceAxis axis) const;
  double pixelsPerMm(SliceAxis axis) const;

  // The 2D pane under a window pixel (y down), if any; in3dPane for the fourth.
  std::optional<SliceAxis> paneAt(double x, double y) const;
  bool in3dPane(double x, double y) const { return paneRect3d().contains(x, y); }
  // The pane and the voxel on its current slice under a window pixel; nullopt off the images.
  std::optional<SlicePick> pick(double x, double y) const;
  // The voxel under a pixel of one pane's image, even past its edge (clamped into the slice):
  // what a seed being dragged follows.
  glm::ivec3 pickClamped(SliceAxis axis, double x, double y) const;
  // The centre of `voxel` as drawn in the pane of `axis` (window pixels, y down); the voxel's
  // coordinate along the pane's normal is ignored (it is taken to be on the current slice).
  glm::dvec2 pixelOf(SliceAxis axis, const glm::ivec3& voxel) const;
  glm::dvec2 pixelOfDisplay(SliceAxis axis, glm::dvec2 uv) const;

  // The camera of a 2D pane: looking at the current slice's plane in patient mm, screen right and
  // up as orientation() says, and an orthographic projection that puts the slice on imageRect.
  glm::dmat4 viewMatrix(SliceAxis axis) const;
  glm::dmat4 projectionMatrix(SliceAxis axis) const;

 private:
  pipeline::VolumeGeometry geometry_;
  std::array<SliceOrientation, 3> orientations_;
  glm::ivec3 slices_{0};
  glm::ivec2 size_{1};
};

}  // namespace hes::seeds
