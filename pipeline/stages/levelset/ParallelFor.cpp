#include "ParallelFor.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <algorithm>

namespace hes::pipeline::levelset {

void parallelFor(std::size_t count, int threads,
                 const std::function<void(std::size_t, std::size_t)>& body) {
  std::size_t n = std::size_t(std::max(1, threads));
  if (count < 4096 || n == 1) {
    body(0, count);
    return;
  }
  // The slices are fixed by `threads` alone, whoever runs them, so that sums taken per slice add
  // up alike on every run. TBB's threads stay up between calls: a narrow-band step is over in
  // about a millisecond, and starting threads of our own took a tenth of that each time.
  const std::size_t chunk = (count + n - 1) / n;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, 1),
      [&](const tbb::blocked_range<std::size_t>& slices) {
        for (std::size_t t = slices.begin(); t != slices.end(); ++t) {
          const std::size_t b = std::min(count, t * chunk), e = std::min(count, (t + 1) * chunk);
          if (b < e) body(b, e);
        }
      },
      tbb::simple_partitioner());
}

}  // namespace hes::pipeline::levelset
