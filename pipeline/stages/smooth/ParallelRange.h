#pragma once

#include <cstddef>
#include <functional>

namespace hes::pipeline::smooth {

// Calls body(begin, end) on two halves of [0, count), on TBB's threads. Below
// `minimumForThreads` it runs inline: handing work to another thread would cost more than a
// small mesh's whole round.
void parallelRange(std::size_t count, std::size_t minimumForThreads,
                   const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace hes::pipeline::smooth
