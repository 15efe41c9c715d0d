// hes-device-check URI TICKS: opens URI through the plugin registry (HES_PLUGIN_PATH first), as
// hes-view --haptic does, runs TICKS servo-loop ticks on it at 1 kHz with no scene, and prints
// the spec and where the tip went, one "tip X Y Z" line (mm) per hundred ticks. Exit 1 if the
// device is not found, does not open, or gives no valid or a non-finite reading.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

#include "sg/haptics/HapticDevice.h"
#include "sg/haptics/ServoLoop.h"
#include "sg/io/Plugin.h"
#include "sg/io/Registry.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: hes-device-check URI TICKS\n");
    return 2;
  }
  const std::string uri = argv[1];
  int ticks = 0;
  if (std::sscanf(argv[2], "%d", &ticks) != 1 || ticks < 1 || ticks > 100000) {
    std::fprintf(stderr, "hes-device-check: TICKS must be from 1 to 100000, not '%s'\n", argv[2]);
    return 2;
  }
  sg::Registry& registry = sg::Registry::instance();
  const sg::PluginRecord* record =
      registry.findPlugin(HES_PLUGIN_DEVICE, uri.substr(0, uri.find(':')));
  sg::ref_ptr<sg::Object> made(record && record->create ? record->create() : nullptr);
  auto* device = dynamic_cast<sg::haptics::HapticDevice*>(made.get());
  if (!device) {
    std::fprintf(stderr, "hes-device-check: no device plugin opens '%s'; searched %s\n",
                 uri.c_str(), registry.describeSearch().c_str());
    return 1;
  }
  std::printf("plugin %s from %s\n", record->name.c_str(), record->path.c_str());
  std::string why;
  if (!device->open(uri, why)) {
    std::fprintf(stderr, "hes-device-check: cannot open %s: %s\n", uri.c_str(), why.c_str());
    return 1;
  }
  const sg::haptics::DeviceSpec spec = device->spec();
  std::printf("spec %s dof %d peak %.1f N\n", spec.name.c_str(), spec.degreesOfFreedom,
              spec.maxPeakForceN);

  sg::haptics::ServoConfig config;
  config.realtimePriority = false;
  sg::haptics::ServoLoop loop(sg::ref_ptr<sg::haptics::HapticDevice>(device), config);
  int valid = 0;
  auto next = std::chrono::steady_clock::now();
  for (int n = 0; n < ticks; ++n) {
    const sg::haptics::TickRecord& tick = loop.tick(sg::haptics::ServoLoop::monotonicNs());
    // The tip in device millimetres (scene units are mm with the default config).
    const glm::dvec3 tip = loop.sceneToDevice(tick.tip) * 1e3;
    if (!std::isfinite(tip.x) || !std::isfinite(tip.y) || !std::isfinite(tip.z)) {
      std::fprintf(stderr, "hes-device-check: non-finite tip at tick %d\n", n);
      return 1;
    }
    if (device->read().valid) ++valid;
    if (n % 100 == 0) std::printf("tip %.3f %.3f %.3f\n", tip.x, tip.y, tip.z);
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
  }
  device->close();
  std::printf("ticks %llu valid %d\n", static_cast<unsigned long long>(loop.ticks()), valid);
  if (valid != ticks) {
    std::fprintf(stderr, "hes-device-check: %d of %d readings were valid\n", valid, ticks);
    return 1;
  }
  return 0;
}
