#include "FrameTimes.h"

#include <algorithm>
#include <numeric>

namespace hes {

double FrameTimes::mean() const {
  if (ms.empty()) return 0.0;
  return std::accumulate(ms.begin(), ms.end(), 0.0) / double(ms.size());
}

double FrameTimes::median() const {
  if (ms.empty()) return 0.0;
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t mid = sorted.size() / 2;
  return sorted.size() % 2 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
}

}  // namespace hes
