#pragma once

#include <vector>

#include "sg/core/ref_ptr.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Node.h"

namespace hes_test {

// Every Geometry under a node, in traversal order.
std::vector<sg::ref_ptr<sg::Geometry>> collectGeometries(const sg::ref_ptr<sg::Node>& root);

}  // namespace hes_test
