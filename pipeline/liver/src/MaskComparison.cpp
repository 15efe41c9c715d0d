#include "liver/MaskComparison.h"

#include <cstddef>
#include <string>

namespace hes::pipeline {

double maskVolumeMl(const LabelVolume& mask) {
  std::size_t inside = 0;
  for (auto v : mask.voxels)
    inside += v != 0;
  const glm::dvec3 s = mask.geometry.spacing;
  return double(inside) * s.x * s.y * s.z / 1000.0;
}

std::variant<MaskComparison, sg::Diagnostic> compareMasks(const LabelVolume& result,
                                                          const LabelVolume& truth,
                                                          const std::string& truthName) {
  // 1e-3 mm: a mask written by another tool carries its geometry through decimal text.
  if (!result.geometry.sameGrid(truth.geometry, 1e-3) ||
      result.voxels.size() != truth.voxels.size()) {
    const auto d = truth.geometry.dims, r = result.geometry.dims;
    return sg::Diagnostic::inFile(
        truthName, "the truth mask (" + std::to_string(d.x) + "x" + std::to_string(d.y) + "x" +
                       std::to_string(d.z) + ") is not on the grid of the result (" +
                       std::to_string(r.x) + "x" + std::to_string(r.y) + "x" + std::to_string(r.z) +
                       ", or other spacing, origin or direction)");
  }
  std::size_t both = 0, a = 0, b = 0;
  for (std::size_t n = 0; n < result.voxels.size(); ++n) {
    const bool inResult = result.voxels[n] != 0, inTruth = truth.voxels[n] != 0;
    a += inResult;
    b += inTruth;
    both += inResult && inTruth;
  }
  MaskComparison comparison;
  comparison.dice = a + b == 0 ? 1.0 : 2.0 * double(both) / double(a + b);
  comparison.volumeMl = maskVolumeMl(result);
  comparison.truthVolumeMl = maskVolumeMl(truth);
  return comparison;
}

}  // namespace hes::pipeline
