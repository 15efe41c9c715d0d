#pragma once

// The liver pipeline of `hes-pipeline liver` as a library call: a DICOM series (or a MetaImage
// volume), three seeds and a threshold window to a textured, lit, touchable liver scene in an
// output folder. The command line and the viewer (in a background thread, with a progress bar and
// a Cancel button) run the same job.

#include <filesystem>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "liver/SegmentationSource.h"
#include "pipeline/stage/Runner.h"
#include "pipeline/volume/Volume.h"
#include "sg/io/Diagnostic.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Node.h"

namespace hes::liver {

// What one run needs. Build it with liverJobForSeries() (a viewer's series and clicks) or
// liverJobFromRequest() (command-line style arguments, --case included), or fill it in.
struct LiverJobInput {
  std::string sourceStage;                 // "dicom" or "volume"
  pipeline::ParameterValues sourceValues;  // dicom: folder (and series); volume: file
  std::string sourcePath;           // the folder or file: the input hash and case.json's "series"
  std::vector<glm::ivec3> seeds;    // three voxel seeds [i, j, k], or
  std::vector<glm::dvec3> seedsMm;  // three seeds in patient mm, each to its nearest voxel
  double lower = 0, upper = 0;      // the threshold window, lower < upper
  std::string preset = "paper";     // a preset name (share/hes/presets) or a JSON file
  std::filesystem::path program;    // argv[0]-derived, to find installed presets; may be empty
  std::filesystem::path out;        // the output folder, made when missing
  bool keep = false;                // also every step's output, in OUT/steps/
  std::string truth;                // a reference mask (.mha or DICOM folder), or empty
};

// The progress of a job: the nine steps of the graph in turn (stageStarted, progress within the
// step, stageFinished), on the thread that runs the job. cancelled() (from ProgressSink) is asked
// between steps, inside the long ones and between the files written at the end; true stops the
// job. Override what you show; defaults do nothing. An override of cancelled() reads an atomic
// set by the viewer's thread.
class LiverJobObserver : public pipeline::RunObserver {
 public:
  void stageStarted(std::size_t, std::size_t, const std::string&) override {}
  void stageFinished(std::size_t, const std::string&, double, bool) override {}
};

struct LiverJobResult {
  // Set when the job failed or was cancelled; it names the input, file or stage at fault. A job
  // that failed or was cancelled leaves no file of this run behind (with `keep`, a failed job
  // that was not cancelled keeps OUT/steps/ of the steps that ran: they are what one looks at).
  std::optional<sg::Diagnostic> error;
  bool cancelled = false;
  bool ok() const { return !error; }

  // Every file written, in order: steps/ (with keep), liver.osgt, its textures, liver.ply,
  // liver_mask.mha, case.json, report.json.
  std::vector<std::filesystem::path> written;
  std::filesystem::path sceneFile;   // OUT/liver.osgt: the scene, textures beside it
  std::filesystem::path plyFile;     // OUT/liver.ply: the model with its texture coordinates
  std::filesystem::path maskFile;    // OUT/liver_mask.mha: the level set's mask (ITK-SNAP)
  std::filesystem::path caseFile;    // OUT/case.json: seeds, window, series, preset
  std::filesystem::path reportFile;  // OUT/report.json
  nlohmann::json report;             // what report.json holds
  // Set when ok: what liver.osgt and liver_mask.mha hold, to show without reading them back.
  sg::ref_ptr<sg::Node> scene;
  sg::ref_ptr<pipeline::LabelVolume> mask;
  pipeline::RunOutcome outcome;  // the graph's run: stages, timings, warnings
  std::vector<sg::Diagnostic> warnings;
  std::string presetName;
  std::vector<glm::ivec3> seeds;  // the voxel seeds used (seedsMm rounded to voxels)
  double triangles = 0;           // of the model
  double volumeMl = 0;            // the model's enclosed volume
  double totalMs = 0;             // the graph's run
};

// Checks the input (three seeds, lower < upper, the series and the truth exist, the preset
// loads), runs the nine steps through the stage plugins of `registry`, and writes the files into
// input.out. Never throws. The registry is used by the calling thread alone for the job's length:
// a viewer that reads files meanwhile gives the job its own sg::Registry.
LiverJobResult runLiverJob(const LiverJobInput& input, sg::Registry& registry,
                           pipeline::RunObserver& observer);

// The input's own errors, before anything runs (runLiverJob makes them too): each names the
// input at fault ("seeds: three seeds are needed; got 2", "window: the lower threshold (300) must
// be below the upper (200)", "DIR: no such folder", "F.mha: no such volume file", "T.mha: no
// such reference mask"). nullopt when it may run; the preset is checked by the run.
std::optional<sg::Diagnostic> checkLiverJobInput(const LiverJobInput& input);

// A viewer's job: `series` is the DICOM folder or the .mha/.mhd file it opened (which of the two
// decides the source stage), the seeds and the window as the clicks set them.
std::variant<LiverJobInput, sg::Diagnostic> liverJobForSeries(const std::filesystem::path& series,
                                                              const std::vector<glm::ivec3>& seeds,
                                                              double lower, double upper,
                                                              const std::filesystem::path& out);

// A job from command-line style arguments (--case DIR, --dicom DIR or --volume FILE, --seed or
// --seed-mm, --lower, --upper, --truth): the checks of `hes-pipeline liver`, the case's preset
// and truth taken when it names them. The error is the CLI's sentence, naming the option.
std::variant<LiverJobInput, std::string> liverJobFromRequest(
    const pipeline::SegmentationRequest& request, const std::filesystem::path& out);

}  // namespace hes::liver
