#pragma once

#include <cstddef>
#include <functional>

namespace hes::pipeline::levelset {

// Calls body(begin, end) on `threads` contiguous slices of [0, count), the first on the calling
// thread. Small counts run inline: starting threads costs more than they save.
void parallelFor(std::size_t count, int threads,
                 const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace hes::pipeline::levelset
