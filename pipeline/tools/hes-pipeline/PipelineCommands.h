#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "liver/SegmentationSource.h"

namespace hes::pipeline {

struct RunArguments {
  std::string preset, report, keep;
  std::string input;  // replaces the first stage's "folder" or "file" when set
  bool quiet = false;
};

// The series, seeds, window and truth (SegmentationRequest), and what segment writes.
struct SegmentArguments : SegmentationRequest {
  std::string out, mesh, report, keep;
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
  bool havePreset = false;  // --preset given: it wins over the case's
  bool keep = false;        // also every step's output, in OUTDIR/steps/
  bool noTruth = false;     // skip the comparison with the case's reference mask
};

// Each returns the process exit code; messages go to stderr, listings and results to stdout.
int listStages();
int runPreset(const RunArguments& arguments);
int segment(SegmentArguments arguments);
int makePhantom(const PhantomArguments& arguments);
int liver(LiverArguments arguments);

}  // namespace hes::pipeline
