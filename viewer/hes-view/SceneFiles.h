#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "sg/core/ref_ptr.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Group.h"

namespace hes {

// Reads every file through the registry under one group; null, with each failure written to
// `err`, when any file fails.
sg::ref_ptr<sg::Group> loadSceneFiles(sg::Registry& registry, const std::vector<std::string>& files,
                                      std::ostream& err);

}  // namespace hes
