#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hes::pipeline {

struct RunArguments {
  std::string preset, report, keep;
  std::string input;  // replaces the first stage's "folder" or "file" when set
  bool quiet = false;
};

struct SegmentArguments {
  std::string dicom, volume, caseDir, series;
  std::vector<std::string> seeds, seedsMm;
  double lower = 0, upper = 0;
  bool haveLower = false, haveUpper = false;  // --case supplies what is not given
  std::string out, mesh, report, keep, truth;
  bool quiet = false;
};

struct PhantomArguments {
  std::string out;
  std::uint32_t seed = 1;
};

struct LiverArguments {
  SegmentArguments input;  // where the series, seeds and window come from (out/mesh unused)
  std::string out;         // the output folder
  std::string preset = "paper";
  bool keep = false;     // also every step's output, in OUTDIR/steps/
  bool noTruth = false;  // skip the comparison with the case's reference mask
};

// Each returns the process exit code; messages go to stderr, listings and results to stdout.
int listStages();
int runPreset(const RunArguments& arguments);
int segment(SegmentArguments arguments);
int makePhantom(const PhantomArguments& arguments);
int liver(LiverArguments arguments);

}  // namespace hes::pipeline
