#pragma once

#include <iosfwd>

namespace sg {
class Registry;
}

namespace sg::haptics {

// Every device plugin the registry finds, and the devices each enumerates now.
// `program` prefixes the messages on `err` ("hes-view", "hes-haptics").
int listDevices(sg::Registry& registry, std::ostream& out, std::ostream& err, const char* program);

}  // namespace sg::haptics
