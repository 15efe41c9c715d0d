#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "LiverJobThread.h"
#include "pipeline/volume/Volume.h"
#include "seeds/SeedPickingView.h"
#include "sg/io/Registry.h"

namespace hes {

// Where the clinic flow's series comes from and what it starts with (hes-view --dicom, --volume
// or --case, with --seed, --lower, --upper to start from a choice made before).
struct ClinicRequest {
  std::string dicom;    // a DICOM series folder
  std::string series;   // its SeriesInstanceUID when the folder holds several
  std::string volume;   // or a MetaImage volume
  std::string caseDir;  // or a case folder: its case.json names the series, seeds and window
  std::vector<glm::ivec3> seeds;
  std::optional<double> lower, upper;
  std::string out = "out/liver";  // where the run writes the model, the mask and case.json
  std::string preset;             // empty: the case's, else paper (Table 1)
  std::filesystem::path program;  // argv[0], for the installed presets
};

// The clinic flow before the model: the series as three slices with the seeds and the
// threshold window (SeedPickingView), and the liver pipeline run from that choice in the
// background (LiverJobThread).
class ClinicFlow {
 public:
  // Reads the series as the pipeline's first stage reads it (the same plugin), so the voxels
  // picked here are the voxels the run segments. Null, with the reason on `err`, on failure.
  static std::unique_ptr<ClinicFlow> open(sg::Registry& registry, ClinicRequest request,
                                          std::ostream& err);

  seeds::SeedPickingView& view() { return *view_; }
  const pipeline::ImageVolume& volume() const { return *volume_; }
  const ClinicRequest& request() const { return request_; }
  LiverJobThread& job() { return job_; }

  // Starts the run on the view's seeds and window; false with the reason when they are not
  // complete or a run is going.
  bool start(std::string& why);
  // The job's input for the current choice (also what --offscreen prints).
  liver::LiverJobInput jobInput() const;

 private:
  ClinicFlow() = default;

  ClinicRequest request_;
  std::string sourceStage_;
  pipeline::ParameterValues sourceValues_;
  std::string sourcePath_;
  sg::ref_ptr<pipeline::ImageVolume> volume_;
  std::unique_ptr<seeds::SeedPickingView> view_;
  LiverJobThread job_;
};

}  // namespace hes
