#include "seeds/SliceOrientation.h"

#include <cmath>

namespace hes::seeds {
namespace {

glm::dvec3 unit(const glm::dvec3& v) {
  const double l = glm::length(v);
  return l > 0.0 ? v / l : v;
}

}  // namespace

int normalIndexAxis(SliceAxis axis) {
  switch (axis) {
    case SliceAxis::Axial:
      return 2;
    case SliceAxis::Coronal:
      return 1;
    case SliceAxis::Sagittal:
      return 0;
  }
  return 2;
}

const char* sliceAxisName(SliceAxis axis) {
  switch (axis) {
    case SliceAxis::Axial:
      return "axial";
    case SliceAxis::Coronal:
      return "coronal";
    case SliceAxis::Sagittal:
      return "sagittal";
  }
  return "?";
}

SliceOrientation SliceOrientation::of(const pipeline::VolumeGeometry& geometry, SliceAxis axis) {
  SliceOrientation o;
  o.axis = axis;
  o.normal = normalIndexAxis(axis);
  // Patient directions (LPS) that screen right and screen up should show.
  glm::dvec3 right(1.0, 0.0, 0.0);                                     // patient left
  glm::dvec3 up(0.0, 0.0, 1.0);                                        // superior
  if (axis == SliceAxis::Axial) up = glm::dvec3(0.0, -1.0, 0.0);       // anterior
  if (axis == SliceAxis::Sagittal) right = glm::dvec3(0.0, 1.0, 0.0);  // posterior
  const int a = o.normal == 0 ? 1 : 0;
  const int b = o.normal == 2 ? 1 : 2;
  const glm::dvec3 da = unit(geometry.direction[a]);
  const glm::dvec3 db = unit(geometry.direction[b]);
  const bool aAcross = std::abs(glm::dot(da, right)) + std::abs(glm::dot(db, up)) >=
                       std::abs(glm::dot(db, right)) + std::abs(glm::dot(da, up));
  o.horizontal = aAcross ? a : b;
  o.vertical = aAcross ? b : a;
  const glm::dvec3 dh = aAcross ? da : db;
  const glm::dvec3 dv = aAcross ? db : da;
  o.rightward = glm::dot(dh, right) >= 0.0;
  o.downward = glm::dot(dv, up) < 0.0;
  o.size = {geometry.dims[o.horizontal], geometry.dims[o.vertical]};
  o.spacing = {std::abs(geometry.spacing[o.horizontal]), std::abs(geometry.spacing[o.vertical])};
  o.screenRight = o.rightward ? dh : -dh;
  o.screenUp = o.downward ? -dv : dv;
  return o;
}

glm::ivec3 SliceOrientation::voxelAt(int u, int v, int slice) const {
  glm::ivec3 ijk(0);
  ijk[normal] = slice;
  ijk[horizontal] = rightward ? u : size.x - 1 - u;
  ijk[vertical] = downward ? v : size.y - 1 - v;
  return ijk;
}

glm::ivec2 SliceOrientation::displayOf(const glm::ivec3& voxel) const {
  const int h = voxel[horizontal];
  const int w = voxel[vertical];
  return {rightward ? h : size.x - 1 - h, downward ? w : size.y - 1 - w};
}

glm::dvec3 SliceOrientation::indexAt(double u, double v, double slice) const {
  glm::dvec3 ijk(0.0);
  ijk[normal] = slice;
  ijk[horizontal] = rightward ? u : double(size.x - 1) - u;
  ijk[vertical] = downward ? v : double(size.y - 1) - v;
  return ijk;
}

char patientLetter(const glm::dvec3& d) {
  int axis = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(d[c]) > std::abs(d[axis])) axis = c;
  static constexpr char kPositive[] = {'L', 'P', 'S'};
  static constexpr char kNegative[] = {'R', 'A', 'I'};
  return d[axis] >= 0.0 ? kPositive[axis] : kNegative[axis];
}

}  // namespace hes::seeds
