#include "ParallelRange.h"

#include <tbb/parallel_invoke.h>

#include <thread>

namespace hes::pipeline::smooth {

void parallelRange(std::size_t count, std::size_t minimumForThreads,
                   const std::function<void(std::size_t, std::size_t)>& body) {
  if (count < minimumForThreads || std::thread::hardware_concurrency() < 2) {
    body(0, count);
    return;
  }
  // TBB's threads stay up between rounds, where a thread of our own per call cost about 0.1 ms.
  const std::size_t half = count / 2;
  tbb::parallel_invoke([&] { body(0, half); }, [&] { body(half, count); });
}

}  // namespace hes::pipeline::smooth
