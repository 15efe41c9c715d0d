// hes-haptics: the haptic servo loop from the command line: a benchmark on a model with the
// simulated device, and the list of haptic devices the plugins find.

#include <CLI/CLI.hpp>
#include <iostream>

#include "HapticBench.h"
#include "sg/haptics/DeviceList.h"
#include "sg/io/Registry.h"

int main(int argc, char** argv) {
  CLI::App app{"Haptics: benchmark the 1 kHz servo loop, list devices.", "hes-haptics"};
  app.require_subcommand(1);
  hes::haptics::BenchRequest bench;
  double stiffness = 0.0;
  std::string preset;
  double tipRadiusMm = 5.0;
  CLI::App* benchCommand =
      app.add_subcommand("bench", "run the servo loop with the sim device poking MODEL");
  benchCommand->add_option("model", bench.model, "scene with a HapticNode (.osgt)")->required();
  benchCommand->add_option("--seconds", bench.seconds, "how long to run (default 10)");
  auto* stiffnessOption =
      benchCommand->add_option("--stiffness-kpa", stiffness,
                               "Young's modulus in kPa (a measured value; overrides the file)");
  auto* presetOption =
      benchCommand->add_option("--preset", preset, "fibrosis stage: F0, F2, F3, F4, F4+");
  benchCommand->add_option("--tip-radius-mm", tipRadiusMm, "spherical tip radius (default 5)");
  CLI::App* devicesCommand = app.add_subcommand("devices", "list every device plugin's devices");
  CLI11_PARSE(app, argc, argv);

  if (devicesCommand->parsed())
    return sg::haptics::listDevices(sg::Registry::instance(), std::cout, std::cerr, "hes-haptics");
  if (stiffnessOption->count() > 0) bench.stiffnessKPa = stiffness;
  if (presetOption->count() > 0) bench.preset = preset;
  bench.tipRadiusM = tipRadiusMm * 1e-3;
  if (!(bench.tipRadiusM > 0.0 && bench.tipRadiusM < 0.1)) {
    std::cerr << "hes-haptics: --tip-radius-mm must be in (0, 100)\n";
    return 2;
  }
  return hes::haptics::runBench(bench, std::cout, std::cerr);
}
