#include "ParallelRange.h"

#include <thread>

namespace hes::pipeline::smooth {

void parallelRange(std::size_t count, std::size_t minimumForThreads,
                   const std::function<void(std::size_t, std::size_t)>& body) {
  if (count < minimumForThreads || std::thread::hardware_concurrency() < 2) {
    body(0, count);
    return;
  }
  const std::size_t half = count / 2;
  std::thread helper([&] { body(half, count); });
  body(0, half);
  helper.join();
}

}  // namespace hes::pipeline::smooth
