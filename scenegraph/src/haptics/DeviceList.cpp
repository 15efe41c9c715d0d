#include "sg/haptics/DeviceList.h"

#include <ostream>

#include "sg/haptics/HapticDevice.h"
#include "sg/haptics/ScriptedDevice.h"
#include "sg/io/Registry.h"

namespace sg::haptics {

int listDevices(sg::Registry& registry, std::ostream& out, std::ostream& err, const char* program) {
  bool sawSim = false;
  int plugins = 0;
  for (const sg::PluginRecord& record : registry.plugins()) {
    if (record.kind != HES_PLUGIN_DEVICE || !record.create) continue;
    ++plugins;
    sg::ref_ptr<sg::Object> made(record.create());
    auto* device = dynamic_cast<sg::haptics::HapticDevice*>(made.get());
    if (!device) {
      err << program << ": plugin '" << record.name << "' (" << record.path.string()
          << ") made no haptic device\n";
      continue;
    }
    if (record.name == "sim") sawSim = true;
    const auto devices = device->enumerate();
    out << record.name << " (" << record.path.string() << "): " << devices.size()
        << (devices.size() == 1 ? " device" : " devices") << "\n";
    for (const auto& d : devices)
      out << "  " << d.uri << "  " << d.description << "\n";
  }
  if (!sawSim) {
    // The simulated device is always there, plugin or not.
    sg::haptics::ScriptedDevice builtin;
    out << "sim (built in): 1 device\n";
    for (const auto& d : builtin.enumerate())
      out << "  " << d.uri << "  " << d.description << "\n";
  }
  if (plugins == 0)
    err << program << ": no device plugin found in " << registry.describeSearch() << "\n";
  return 0;
}

}  // namespace sg::haptics
