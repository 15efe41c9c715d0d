#pragma once

#include <cstdint>

namespace hes_test {

// Calls of the global operator new made on the calling thread so far (this test binary
// replaces operator new to count them).
std::uint64_t allocationsOnThisThread();

}  // namespace hes_test
