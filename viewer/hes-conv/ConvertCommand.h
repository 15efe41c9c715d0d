#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "sg/io/Options.h"
#include "sg/io/Registry.h"

namespace hes {

struct ConvertRequest {
  std::string input;
  std::string output;
  std::optional<double> smoothDegrees;  // crease angle, when --smooth was given
  sg::Options options;
};

// Reads `input` through the registry, optionally smooths normals, writes `output`. Returns the
// process exit code; what happened goes to `out`, problems to `err`.
int convert(sg::Registry& registry, const ConvertRequest& request, std::ostream& out,
            std::ostream& err);

}  // namespace hes
