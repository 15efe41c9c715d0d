#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/volume/LargePageAllocator.h"
#include "pipeline/volume/VolumeGeometry.h"
#include "sg/core/Inherit.h"
#include "sg/core/Object.h"

namespace hes::pipeline {

// A scalar voxel grid with its patient geometry. Reference counted so that stages hand volumes
// to each other without copies.
template <class T>
class Volume : public sg::Inherit<sg::Object, Volume<T>> {
 public:
  using value_type = T;

  Volume() = default;
  explicit Volume(const VolumeGeometry& g, T fill = T{})
      : geometry(g), voxels(g.voxelCount(), fill) {}

  VolumeGeometry geometry;
  VoxelBuffer<T> voxels;
  // DICOM's Modality ("CT", "MR", ...), empty when unknown: CT values are calibrated Hounsfield
  // units, MR signal is not, and stages may treat their thresholds differently.
  std::string modality;

  T& at(int i, int j, int k) { return voxels[geometry.index(i, j, k)]; }
  const T& at(int i, int j, int k) const { return voxels[geometry.index(i, j, k)]; }
};

// Intensities as float: CT Hounsfield units or MR signal, rescale slope and intercept applied.
using ImageVolume = Volume<float>;
// A mask: 0 outside, non-zero (1) inside.
using LabelVolume = Volume<std::uint8_t>;

}  // namespace hes::pipeline
