#pragma once

#include <string>
#include <vector>

namespace hes::pipeline {

struct SegmentArguments {
  std::string dicom, volume, series;
  std::vector<std::string> seeds, seedsMm;
  double lower = 0, upper = 0;
  std::string out, mesh, report;
  bool quiet = false;
};

// Each returns the process exit code; messages go to stderr, listings to stdout.
int listStages();
int runPreset(const std::string& preset, const std::string& report, bool quiet);
int segment(const SegmentArguments& arguments);

}  // namespace hes::pipeline
