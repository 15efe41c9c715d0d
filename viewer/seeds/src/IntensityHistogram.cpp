#include "seeds/IntensityHistogram.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hes::seeds {

IntensityHistogram::IntensityHistogram(const pipeline::ImageVolume& volume) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  bool whole = true;
  for (float value : volume.voxels) {
    if (!std::isfinite(value)) continue;
    lo = std::min(lo, double(value));
    hi = std::max(hi, double(value));
    if (whole && std::floor(value) != value) whole = false;
  }
  if (lo > hi) {  // no finite voxel
    cumulative_.assign(2, 0);
    return;
  }
  minimum_ = lo;
  maximum_ = hi;
  std::int64_t bins = kBins;
  exact_ = whole && hi - lo + 1.0 <= double(kMaxExactBins);
  if (exact_) {
    bins = std::int64_t(hi - lo) + 1;
    binWidth_ = 1.0;
  } else {
    binWidth_ = hi > lo ? (hi - lo) / double(kBins) : 1.0;
  }
  std::vector<std::uint64_t> counts(std::size_t(bins), 0);
  for (float value : volume.voxels) {
    if (!std::isfinite(value)) continue;
    counts[std::size_t(std::clamp<std::int64_t>(binOf(value), 0, bins - 1))]++;
  }
  cumulative_.assign(std::size_t(bins) + 1, 0);
  for (std::size_t b = 0; b < counts.size(); ++b)
    cumulative_[b + 1] = cumulative_[b] + counts[b];
}

std::int64_t IntensityHistogram::binOf(double value) const {
  return std::int64_t(std::floor((value - minimum_) / binWidth_));
}

double IntensityHistogram::valueOf(std::int64_t bin) const {
  return minimum_ + double(bin) * binWidth_;
}

std::uint64_t IntensityHistogram::countInside(double lower, double upper) const {
  if (!(lower <= upper) || cumulative_.size() < 2 || total() == 0) return 0;
  const std::int64_t last = std::int64_t(cumulative_.size()) - 2;
  if (upper < minimum_ || lower > maximum_) return 0;
  std::int64_t first = 0;
  std::int64_t end = last;
  if (exact_) {
    // Whole-number voxels: those from ceil(lower) to floor(upper).
    first = std::int64_t(std::ceil(std::max(lower, minimum_) - minimum_));
    end = std::int64_t(std::floor(std::min(upper, maximum_) - minimum_));
  } else {
    first = std::clamp<std::int64_t>(binOf(lower), 0, last);
    end = std::clamp<std::int64_t>(binOf(upper), 0, last);
  }
  if (first > end) return 0;
  return cumulative_[std::size_t(end) + 1] - cumulative_[std::size_t(first)];
}

double IntensityHistogram::percentile(double p) const {
  if (total() == 0) return minimum_;
  const double wanted = std::clamp(p, 0.0, 100.0) / 100.0 * double(total());
  // The first bin whose cumulative count (through it) reaches `wanted`.
  auto it = std::lower_bound(cumulative_.begin() + 1, cumulative_.end(),
                             std::uint64_t(std::ceil(std::max(wanted, 1.0))));
  const std::int64_t bin = std::int64_t(it - cumulative_.begin()) - 1;
  return std::min(valueOf(bin), maximum_);
}

}  // namespace hes::seeds
