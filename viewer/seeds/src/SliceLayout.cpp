#include "seeds/SliceLayout.h"

#include <algorithm>
#include <cmath>

namespace hes::seeds {

SliceLayout::SliceLayout(const pipeline::VolumeGeometry& geometry, glm::ivec3 slices, int width,
                         int height)
    : geometry_(geometry) {
  for (SliceAxis axis : kSliceAxes)
    orientations_[int(axis)] = SliceOrientation::of(geometry, axis);
  setSlices(slices);
  resize(width, height);
}

void SliceLayout::resize(int width, int height) {
  size_ = {std::max(width, 1), std::max(height, 1)};
}

void SliceLayout::setSlices(glm::ivec3 slices) {
  for (int c = 0; c < 3; ++c)
    slices_[c] = std::clamp(slices[c], 0, std::max(geometry_.dims[c] - 1, 0));
}

namespace {

// Pane column/row in the 2x2 grid: axial (0,0), sagittal (1,0), coronal (0,1), 3D (1,1).
glm::ivec2 cellOf(SliceAxis axis) {
  switch (axis) {
    case SliceAxis::Axial:
      return {0, 0};
    case SliceAxis::Sagittal:
      return {1, 0};
    case SliceAxis::Coronal:
      return {0, 1};
  }
  return {0, 0};
}

// x, y (top, y down), width and height of a cell of the grid.
glm::ivec4 cellRect(glm::ivec2 size, glm::ivec2 cell) {
  const int leftW = std::max((size.x - SliceLayout::kGap) / 2, 1);
  const int topH = std::max((size.y - SliceLayout::kGap) / 2, 1);
  const int rightX = leftW + SliceLayout::kGap;
  const int bottomY = topH + SliceLayout::kGap;
  const int x = cell.x == 0 ? 0 : rightX;
  const int y = cell.y == 0 ? 0 : bottomY;
  const int w = cell.x == 0 ? leftW : std::max(size.x - rightX, 1);
  const int h = cell.y == 0 ? topH : std::max(size.y - bottomY, 1);
  return {x, y, w, h};
}

}  // namespace

PixelRect SliceLayout::paneRect(SliceAxis axis) const {
  const glm::ivec4 r = cellRect(size_, cellOf(axis));
  return {glm::dvec2(r.x, r.y), glm::dvec2(r.z, r.w)};
}

PixelRect SliceLayout::paneRect3d() const {
  const glm::ivec4 r = cellRect(size_, {1, 1});
  return {glm::dvec2(r.x, r.y), glm::dvec2(r.z, r.w)};
}

glm::ivec4 SliceLayout::viewport(SliceAxis axis) const {
  const glm::ivec4 r = cellRect(size_, cellOf(axis));
  return {r.x, size_.y - r.y - r.w, r.z, r.w};
}

glm::ivec4 SliceLayout::viewport3d() const {
  const glm::ivec4 r = cellRect(size_, {1, 1});
  return {r.x, size_.y - r.y - r.w, r.z, r.w};
}

double SliceLayout::pixelsPerMm(SliceAxis axis) const {
  const SliceOrientation& o = orientation(axis);
  const PixelRect pane = paneRect(axis);
  const glm::dvec2 mm = glm::dvec2(o.size) * o.spacing;
  const double w = std::max(pane.size.x - 2.0 * kMargin, 1.0);
  const double h = std::max(pane.size.y - 2.0 * kMargin, 1.0);
  if (mm.x <= 0.0 || mm.y <= 0.0) return 1.0;
  return std::min(w / mm.x, h / mm.y);
}

PixelRect SliceLayout::imageRect(SliceAxis axis) const {
  const SliceOrientation& o = orientation(axis);
  const PixelRect pane = paneRect(axis);
  const glm::dvec2 size = glm::dvec2(o.size) * o.spacing * pixelsPerMm(axis);
  return {pane.topLeft + 0.5 * (pane.size - size), size};
}

std::optional<SliceAxis> SliceLayout::paneAt(double x, double y) const {
  for (SliceAxis axis : kSliceAxes)
    if (paneRect(axis).contains(x, y)) return axis;
  return std::nullopt;
}

std::optional<SlicePick> SliceLayout::pick(double x, double y) const {
  const std::optional<SliceAxis> axis = paneAt(x, y);
  if (!axis) return std::nullopt;
  const PixelRect image = imageRect(*axis);
  if (!image.contains(x, y)) return std::nullopt;
  const SliceOrientation& o = orientation(*axis);
  const glm::dvec2 voxel = image.size / glm::dvec2(o.size);
  const int u = std::clamp(int(std::floor((x - image.topLeft.x) / voxel.x)), 0, o.size.x - 1);
  const int v = std::clamp(int(std::floor((y - image.topLeft.y) / voxel.y)), 0, o.size.y - 1);
  return SlicePick{*axis, o.voxelAt(u, v, slice(*axis))};
}

glm::ivec3 SliceLayout::pickClamped(SliceAxis axis, double x, double y) const {
  const PixelRect image = imageRect(axis);
  const SliceOrientation& o = orientation(axis);
  const glm::dvec2 voxel = image.size / glm::dvec2(o.size);
  const int u = std::clamp(int(std::floor((x - image.topLeft.x) / voxel.x)), 0, o.size.x - 1);
  const int v = std::clamp(int(std::floor((y - image.topLeft.y) / voxel.y)), 0, o.size.y - 1);
  return o.voxelAt(u, v, slice(axis));
}

glm::dvec2 SliceLayout::pixelOfDisplay(SliceAxis axis, glm::dvec2 uv) const {
  const PixelRect image = imageRect(axis);
  const glm::dvec2 voxel = image.size / glm::dvec2(orientation(axis).size);
  return image.topLeft + (uv + 0.5) * voxel;
}

glm::dvec2 SliceLayout::pixelOf(SliceAxis axis, const glm::ivec3& voxel) const {
  return pixelOfDisplay(axis, glm::dvec2(orientation(axis).displayOf(voxel)));
}

glm::dmat4 SliceLayout::viewMatrix(SliceAxis axis) const {
  const SliceOrientation& o = orientation(axis);
  const glm::dvec2 mid = 0.5 * glm::dvec2(o.size - 1);
  const glm::dvec3 centre = geometry_.indexToPhysical(o.indexAt(mid.x, mid.y, double(slice(axis))));
  const glm::dvec3 r = o.screenRight;
  const glm::dvec3 u = o.screenUp;
  const glm::dvec3 z = glm::normalize(glm::cross(r, u));
  // Rows r, u, z: world -> eye, the eye at the slice's centre.
  glm::dmat4 view(1.0);
  for (int c = 0; c < 3; ++c) {
    view[c][0] = r[c];
    view[c][1] = u[c];
    view[c][2] = z[c];
  }
  view[3] = glm::dvec4(-glm::dot(r, centre), -glm::dot(u, centre), -glm::dot(z, centre), 1.0);
  return view;
}

glm::dmat4 SliceLayout::projectionMatrix(SliceAxis axis) const {
  // The slice's centre sits at the image's centre, which is the pane's centre.
  const PixelRect pane = paneRect(axis);
  const double s = pixelsPerMm(axis);
  const double hx = 0.5 * pane.size.x / s;
  const double hy = 0.5 * pane.size.y / s;
  const glm::dvec3 extent = glm::dvec3(geometry_.dims) * glm::abs(geometry_.spacing);
  const double depth = glm::length(extent) + 1.0;
  // Orthographic: x in [-hx, hx] -> [-1, 1], y likewise, eye z in [-depth, depth].
  glm::dmat4 p(1.0);
  p[0][0] = 1.0 / hx;
  p[1][1] = 1.0 / hy;
  p[2][2] = -1.0 / depth;
  return p;
}

}  // namespace hes::seeds
