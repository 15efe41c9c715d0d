#include "pipeline/volume/VolumeGeometry.h"

#include <cmath>

namespace hes::pipeline {

bool VolumeGeometry::sameGrid(const VolumeGeometry& other, double tolerance) const {
  if (dims != other.dims) return false;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(spacing[a] - other.spacing[a]) > tolerance) return false;
    if (std::abs(origin[a] - other.origin[a]) > tolerance) return false;
    for (int b = 0; b < 3; ++b)
      if (std::abs(direction[a][b] - other.direction[a][b]) > tolerance) return false;
  }
  return true;
}

}  // namespace hes::pipeline
