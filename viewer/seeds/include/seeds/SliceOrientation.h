#pragma once

#include <glm/glm.hpp>

#include "pipeline/volume/VolumeGeometry.h"

namespace hes::seeds {

// The pane a slice is shown in, named by the index axis it cuts: the axial pane shows the
// (i, j) plane at slice k, the coronal pane the (i, k) plane at slice j, the sagittal pane the
// (j, k) plane at slice i (a series acquired axially, as the clinic's are).
enum class SliceAxis { Axial, Coronal, Sagittal };

inline constexpr SliceAxis kSliceAxes[] = {SliceAxis::Axial, SliceAxis::Coronal,
                                           SliceAxis::Sagittal};

// 2 (k) for axial, 1 (j) for coronal, 0 (i) for sagittal.
int normalIndexAxis(SliceAxis axis);
const char* sliceAxisName(SliceAxis axis);

// How a pane lays its slice on screen, in radiological convention: patient left on screen right
// (axial, coronal), anterior up (axial), superior up (coronal, sagittal), anterior on the left
// (sagittal). Each in-plane index axis goes to the screen axis its patient direction (a column
// of the direction matrix) is closest to, flipped where it points the other way, so flipped or
// permuted directions still show the patient the right way round. Display coordinates (u, v)
// count voxels from the left and from the top.
struct SliceOrientation {
  SliceAxis axis = SliceAxis::Axial;
  int normal = 2;                         // index axis of the slice number
  int horizontal = 0;                     // index axis along screen x
  int vertical = 1;                       // index axis along screen y
  bool rightward = true;                  // the horizontal index grows to the right
  bool downward = true;                   // the vertical index grows downwards
  glm::ivec2 size{0};                     // voxels across and down
  glm::dvec2 spacing{1.0};                // mm per voxel across and down
  glm::dvec3 screenRight{1.0, 0.0, 0.0};  // unit patient directions (LPS) of screen x and
  glm::dvec3 screenUp{0.0, 1.0, 0.0};     // screen up as drawn

  static SliceOrientation of(const pipeline::VolumeGeometry& geometry, SliceAxis axis);

  // Voxel at display column u, row v on slice `slice`.
  glm::ivec3 voxelAt(int u, int v, int slice) const;
  // Display column and row of a voxel (its slice coordinate ignored).
  glm::ivec2 displayOf(const glm::ivec3& voxel) const;
  // The same in continuous index coordinates (for the quad corners at -0.5 and size - 0.5).
  glm::dvec3 indexAt(double u, double v, double slice) const;
};

// The patient direction letter (L R P A S I) a unit LPS direction points to most.
char patientLetter(const glm::dvec3& direction);

}  // namespace hes::seeds
