#pragma once

#include <vector>

namespace hes {

// Milliseconds per frame, and the two figures benchmarks quote.
struct FrameTimes {
  std::vector<double> ms;

  double mean() const;
  double median() const;
};

}  // namespace hes
