#pragma once

#include <variant>

#include "pipeline/volume/Volume.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

// How a segmentation compares with a reference mask on the same grid.
struct MaskComparison {
  double dice = 0.0;  // 2|A and B| / (|A| + |B|); 1 when both are empty
  double volumeMl = 0.0;
  double truthVolumeMl = 0.0;
};

// Millilitres inside the mask: non-zero voxels times the voxel volume.
double maskVolumeMl(const LabelVolume& mask);

// Refuses masks on different grids (the message names `truthName`), since a voxelwise Dice of
// two grids means nothing.
std::variant<MaskComparison, sg::Diagnostic> compareMasks(const LabelVolume& result,
                                                          const LabelVolume& truth,
                                                          const std::string& truthName);

}  // namespace hes::pipeline
