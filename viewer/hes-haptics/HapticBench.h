#pragma once

#include <iosfwd>
#include <optional>
#include <string>

namespace hes::haptics {

struct BenchRequest {
  std::string model;
  double seconds = 10.0;
  std::optional<double> stiffnessKPa;  // overrides the file's material
  std::optional<std::string> preset;   // F0, F2, F3, F4, F4+
  double tipRadiusM = 0.005;
};

// Runs the servo thread with the sim device poking the model and prints `key: value` lines.
// Returns the exit code; messages go to `err`.
int runBench(const BenchRequest& request, std::ostream& out, std::ostream& err);

}  // namespace hes::haptics
