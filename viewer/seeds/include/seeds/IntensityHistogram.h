#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/volume/Volume.h"

namespace hes::seeds {

// The intensities of a whole volume, counted once so that the seed-picking view can say how many
// voxels a threshold window holds at every key press without touching the voxels. Volumes of
// whole numbers spanning at most 2^20 values (CT, MR: the usual case) get one bin per value, and
// counts are then exact for any thresholds; others get 65536 equal bins, and a count is then the
// bins that the thresholds fall into and between (exact to one bin). NaN voxels are left out.
class IntensityHistogram {
 public:
  static constexpr std::int64_t kMaxExactBins = 1 << 20;
  static constexpr std::int64_t kBins = 1 << 16;

  IntensityHistogram() = default;
  explicit IntensityHistogram(const pipeline::ImageVolume& volume);

  // Voxels v with lower <= v <= upper.
  std::uint64_t countInside(double lower, double upper) const;
  // The smallest intensity with at least p percent (0..100) of the voxels at or below it.
  double percentile(double p) const;
  double minimum() const { return minimum_; }
  double maximum() const { return maximum_; }
  std::uint64_t total() const { return cumulative_.empty() ? 0 : cumulative_.back(); }
  bool exact() const { return exact_; }

 private:
  std::int64_t binOf(double value) const;  // unclamped
  double valueOf(std::int64_t bin) const;

  double minimum_ = 0.0;
  double maximum_ = 0.0;
  double binWidth_ = 1.0;
  bool exact_ = true;
  // cumulative_[b] = voxels in bins before b; size bins + 1.
  std::vector<std::uint64_t> cumulative_;
};

}  // namespace hes::seeds
