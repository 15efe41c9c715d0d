#pragma once

#include <cstddef>
#include <functional>

namespace hes::pipeline::levelset {

// Calls body(begin, end) on `threads` contiguous slices of [0, count), spread over TBB's threads.
// Small counts run inline: handing them over costs more than it saves.
void parallelFor(std::size_t count, int threads,
                 const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace hes::pipeline::levelset
