#include "ParallelFor.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace hes::pipeline::levelset {

void parallelFor(std::size_t count, int threads,
                 const std::function<void(std::size_t, std::size_t)>& body) {
  std::size_t n = std::size_t(std::max(1, threads));
  if (count < 4096 || n == 1) {
    body(0, count);
    return;
  }
  std::vector<std::thread> workers;
  std::size_t chunk = (count + n - 1) / n;
  for (std::size_t t = 1; t < n; ++t) {
    std::size_t b = std::min(count, t * chunk), e = std::min(count, (t + 1) * chunk);
    if (b < e) workers.emplace_back(body, b, e);
  }
  body(0, std::min(count, chunk));
  for (auto& w : workers)
    w.join();
}

}  // namespace hes::pipeline::levelset
