#pragma once

#include <ostream>

#include "sg/io/Registry.h"

namespace hes {

// `hes-conv --formats`: every plugin, what it reads and writes, and where it came from.
void printFormats(sg::Registry& registry, std::ostream& out);

}  // namespace hes
