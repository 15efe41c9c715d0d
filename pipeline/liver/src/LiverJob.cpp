#include "liver/LiverJob.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <system_error>

#include "liver/CaseFile.h"
#include "liver/LiverPreset.h"
#include "liver/OutputFiles.h"
#include "liver/TruthComparison.h"
#include "pipeline/mesh/SurfaceMesh.h"
#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/StageGraph.h"
#include "pipeline/volume/Volume.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/state/StateSet.h"

namespace hes::liver {
namespace {

namespace fs = std::filesystem;
using pipeline::ParameterValues;

// Steps of the graph, by name, so the outputs can be found after the run.
enum Step : std::size_t {
  kSource,
  kLevelset,
  kSurface,
  kSmooth,
  kDecimateHpm,
  kDecimateLpm,
  kUv,
  kTexture,
  kScene,
  kStepCount
};

const sg::Geometry* firstGeometry(const sg::Node* node) {
  if (const auto* geometry = dynamic_cast<const sg::Geometry*>(node)) return geometry;
  if (const auto* group = dynamic_cast<const sg::Group*>(node)) {
    for (const auto& child : group->children) {
      if (const auto* found = firstGeometry(child.get())) return found;
    }
  }
  return nullptr;
}

double countOf(const pipeline::StageRecord& record, const std::string& key) {
  for (const auto& [name, value] : record.counts) {
    if (name == key) return value;
  }
  return -1.0;
}

std::string seedsText(const std::vector<glm::dvec3>& seeds) {
  std::string text;
  for (const auto& s : seeds) {
    text += (text.empty() ? "" : ";") + pipeline::shortestText(s.x) + "," +
            pipeline::shortestText(s.y) + "," + pipeline::shortestText(s.z);
  }
  return text;
}

// The files and folders a job makes, so that a job that does not finish takes them back.
class Ledger {
 public:
  // Makes `folder` and its missing parents, remembering which were missing.
  bool makeFolder(const fs::path& folder) {
    std::vector<fs::path> missing;
    std::error_code ec;
    for (fs::path p = folder; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      missing.push_back(p);
      if (p == p.parent_path()) break;
    }
    fs::create_directories(folder, ec);
    if (ec || !fs::is_directory(folder, ec)) return false;
    folders_.insert(folders_.end(), missing.rbegin(), missing.rend());
    return true;
  }
  void wrote(const fs::path& file) { files_.push_back(file); }
  const std::vector<fs::path>& files() const { return files_; }
  // Everything written, then the folders made, deepest first, where they are empty.
  void rollBack() {
    pipeline::removeQuietly(files_);
    files_.clear();
    std::error_code ec;
    for (auto it = folders_.rbegin(); it != folders_.rend(); ++it) {
      if (fs::is_empty(*it, ec)) fs::remove(*it, ec);
    }
    folders_.clear();
  }

 private:
  std::vector<fs::path> files_;
  std::vector<fs::path> folders_;
};

// Each step's output in OUTDIR/steps/NN-stage[-role].mha or .ply, for a look at the
// intermediates (ITK-SNAP, 3D Slicer, MeshLab).
std::optional<sg::Diagnostic> keepSteps(const pipeline::RunOutcome& outcome, const fs::path& folder,
                                        sg::Registry& registry, Ledger& ledger) {
  for (std::size_t n = 0; n < outcome.outputs.size(); ++n) {
    const auto* object = outcome.outputs[n].get();
    const bool volume = dynamic_cast<const pipeline::ImageVolume*>(object) ||
                        dynamic_cast<const pipeline::LabelVolume*>(object);
    const bool mesh = dynamic_cast<const pipeline::SurfaceMesh*>(object) != nullptr;
    if (!volume && !mesh) continue;  // the textures and the scene are the job's outputs
    if (!ledger.makeFolder(folder)) {
      return sg::Diagnostic::inFile(folder.string(), "cannot make the steps folder");
    }
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "%02zu-", n + 1);
    std::string name = prefix + outcome.stages[n].name;
    if (!outcome.stages[n].role.empty()) name += "-" + outcome.stages[n].role;
    const fs::path file = folder / (name + (volume ? ".mha" : ".ply"));
    if (auto error = pipeline::saveOutput(outcome.outputs[n], file, registry)) return error;
    ledger.wrote(file);
  }
  return std::nullopt;
}

// The checks that come before the preset is read (as the command line always made them).
std::optional<sg::Diagnostic> checkShape(const LiverJobInput& in) {
  if (in.sourceStage != "dicom" && in.sourceStage != "volume") {
    return sg::Diagnostic::inFile("source", "'" + in.sourceStage +
                                                "' is no source: dicom (a DICOM folder) or "
                                                "volume (a MetaImage file)");
  }
  if (in.sourcePath.empty()) {
    return sg::Diagnostic::inFile("series", "no DICOM folder or volume file given");
  }
  const bool inMm = !in.seedsMm.empty();
  if (inMm && !in.seeds.empty()) {
    return sg::Diagnostic::inFile("seeds", "give voxel seeds or seeds in mm, not both");
  }
  const std::size_t count = inMm ? in.seedsMm.size() : in.seeds.size();
  if (count != 3) {
    return sg::Diagnostic::inFile("seeds", "three seeds are needed; got " + std::to_string(count));
  }
  if (!(in.lower < in.upper)) {
    return sg::Diagnostic::inFile(
        "window", "the lower threshold (" + pipeline::shortestText(in.lower) +
                      ") must be below the upper (" + pipeline::shortestText(in.upper) + ")");
  }
  std::error_code ec;
  if (in.sourceStage == "dicom" && !fs::is_directory(in.sourcePath, ec)) {
    return sg::Diagnostic::inFile(in.sourcePath, "no such folder");
  }
  if (in.out.empty()) return sg::Diagnostic::inFile("out", "no output folder given");
  if (!in.truth.empty() && !fs::exists(in.truth, ec)) {
    return sg::Diagnostic::inFile(in.truth, "no such reference mask");
  }
  return std::nullopt;
}

std::optional<sg::Diagnostic> checkSourceFile(const LiverJobInput& in) {
  std::error_code ec;
  if (in.sourceStage == "volume" && !fs::is_regular_file(in.sourcePath, ec)) {
    return sg::Diagnostic::inFile(in.sourcePath, "no such volume file");
  }
  return std::nullopt;
}

// The job proper; the caller takes back what it wrote when it returns an error, unless it
// committed.
class Job {
 public:
  Job(const LiverJobInput& input, sg::Registry& registry, pipeline::RunObserver& observer,
      LiverJobResult& result)
      : in_(input), registry_(registry), observer_(observer), result_(result) {}

  std::optional<sg::Diagnostic> run();
  Ledger ledger;
  bool committed = false;  // what was written stays even though the job failed

 private:
  std::optional<sg::Diagnostic> stopIfCancelled() {
    if (!observer_.cancelled()) return std::nullopt;
    result_.cancelled = true;
    return pipeline::cancelledError("liver job, writing " + in_.out.string());
  }
  std::optional<sg::Diagnostic> writeScene(const sg::Node& scene, const sg::Geometry& geometry);
  std::optional<sg::Diagnostic> writeCase(const pipeline::LabelVolume& mask);
  nlohmann::json makeReport() const;

  const LiverJobInput& in_;
  sg::Registry& registry_;
  pipeline::RunObserver& observer_;
  LiverJobResult& result_;
  fs::file_time_type started_ = fs::file_time_type::clock::now();
};

std::optional<sg::Diagnostic> Job::writeScene(const sg::Node& scene, const sg::Geometry& geometry) {
  // The scene first: it saves the two textures beside itself, named by the texture stage.
  std::vector<fs::path> textures;
  if (geometry.stateSet) {
    for (const auto& [unit, texture] : geometry.stateSet->textures) {
      if (texture.image && !texture.image->fileName.empty()) {
        textures.push_back(in_.out / texture.image->fileName);
      }
    }
  }
  sg::Options sceneOptions;
  sceneOptions.set("osgt.writeImages", "true");
  result_.sceneFile = in_.out / "liver.osgt";
  auto sceneWritten = registry_.writeNode(scene, result_.sceneFile, sceneOptions);
  if (!sceneWritten.ok()) {
    // Textures this job wrote before the scene failed go too; older ones stay.
    for (const auto& file : textures) {
      std::error_code ec;
      if (fs::exists(file, ec) && fs::last_write_time(file, ec) >= started_) fs::remove(file, ec);
    }
    return sg::Diagnostic::inFile(result_.sceneFile.string(), sceneWritten.message());
  }
  ledger.wrote(result_.sceneFile);
  for (const auto& file : textures)
    ledger.wrote(file);
  if (auto stop = stopIfCancelled()) return stop;
  result_.plyFile = in_.out / "liver.ply";
  auto plyWritten = registry_.writeNode(geometry, result_.plyFile);
  if (!plyWritten.ok())
    return sg::Diagnostic::inFile(result_.plyFile.string(), plyWritten.message());
  ledger.wrote(result_.plyFile);
  return std::nullopt;
}

std::optional<sg::Diagnostic> Job::writeCase(const pipeline::LabelVolume& mask) {
  pipeline::CaseFile file;
  std::error_code ec;
  file.series = fs::absolute(in_.sourcePath, ec);
  if (ec) file.series = in_.sourcePath;
  file.seeds = in_.seeds;
  // Seeds in mm go to their nearest voxel as the level set stage took them: the mask's grid is
  // the image's.
  for (const auto& mm : in_.seedsMm)
    file.seeds.push_back(glm::ivec3(glm::round(mask.geometry.physicalToIndex(mm))));
  result_.seeds = file.seeds;
  file.lower = in_.lower;
  file.upper = in_.upper;
  if (!in_.truth.empty()) file.groundTruth = fs::absolute(in_.truth, ec);
  // A preset file by its absolute path, so the case repeats from any folder; a name as a name.
  file.preset =
      fs::is_regular_file(in_.preset, ec) ? fs::absolute(in_.preset, ec).string() : in_.preset;
  file.dims = mask.geometry.dims;
  file.spacingMm = mask.geometry.spacing;
  result_.caseFile = in_.out / "case.json";
  if (auto error = pipeline::writeCaseFile(file, in_.out)) return error;
  ledger.wrote(result_.caseFile);
  return std::nullopt;
}

nlohmann::json Job::makeReport() const {
  const auto& outcome = result_.outcome;
  auto report = nlohmann::json::parse(pipeline::reportJson(
      outcome, pipeline::hashInputs({in_.sourcePath}), {{"hes", HES_VERSION}}));
  report["preset"] = result_.presetName;
  report["volume_ml"] = result_.volumeMl;
  report["triangles"] = {{"first_mesh", countOf(outcome.stages[kSurface], "triangles")},
                         {"hpm", countOf(outcome.stages[kDecimateHpm], "triangles_out")},
                         {"lpm", countOf(outcome.stages[kDecimateLpm], "triangles_out")}};
  const auto& uv = outcome.stages[kUv];
  report["texture"] = {{"degenerate_uv_triangles", countOf(uv, "degenerate_uv_triangles")},
                       {"stretch_median", countOf(uv, "stretch_median")},
                       {"stretch_p95", countOf(uv, "stretch_p95")},
                       {"seam_discontinuities", countOf(uv, "seam_discontinuities")}};
  nlohmann::json files = nlohmann::json::array();
  std::error_code ec;
  for (const auto& file : ledger.files())
    files.push_back(fs::relative(file, in_.out, ec).generic_string());
  report["outputs"] = files;
  return report;
}

std::optional<sg::Diagnostic> Job::run() {
  if (auto bad = checkShape(in_)) return bad;
  auto presetLoaded = pipeline::loadLiverPreset(in_.preset, in_.program);
  if (auto* error = std::get_if<sg::Diagnostic>(&presetLoaded)) return *error;
  const auto preset = std::get<pipeline::LiverPreset>(presetLoaded);
  result_.presetName = preset.name;
  if (auto bad = checkSourceFile(in_)) return bad;
  if (!ledger.makeFolder(in_.out)) {
    return sg::Diagnostic::inFile(in_.out.string(), "cannot make the output folder");
  }

  struct Plan {
    std::string stage;
    std::vector<std::size_t> inputs;
    ParameterValues values;
    std::string role;
  };
  const auto presetValues = [&](const std::string& step) {
    auto found = preset.steps.find(step);
    return found == preset.steps.end() ? ParameterValues{} : found->second;
  };
  ParameterValues levelset = presetValues("levelset");
  // The job's seeds and window win over the preset.
  levelset.erase("seeds");
  levelset.erase("seeds_mm");
  if (in_.seedsMm.empty()) {
    levelset["seeds"] = pipeline::formatIVec3List(in_.seeds);
  } else {
    levelset["seeds_mm"] = seedsText(in_.seedsMm);
  }
  levelset["lower"] = pipeline::shortestText(in_.lower);
  levelset["upper"] = pipeline::shortestText(in_.upper);
  std::vector<Plan> plans(kStepCount);
  plans[kSource] = {in_.sourceStage, {}, in_.sourceValues, ""};
  plans[kLevelset] = {"levelset", {kSource}, levelset, ""};
  plans[kSurface] = {"surface", {kLevelset}, presetValues("surface"), ""};
  plans[kSmooth] = {"smooth", {kSurface}, presetValues("smooth"), ""};
  plans[kDecimateHpm] = {"decimate", {kSmooth}, presetValues("decimate_hpm"), "hpm"};
  plans[kDecimateLpm] = {"decimate", {kSmooth}, presetValues("decimate_lpm"), "lpm"};
  plans[kUv] = {"uv", {kDecimateHpm, kDecimateLpm}, presetValues("uv"), ""};
  plans[kTexture] = {"texture", {}, presetValues("texture"), ""};
  plans[kScene] = {"scene", {kUv, kTexture}, presetValues("scene"), ""};
  std::vector<pipeline::GraphStep> steps;
  for (const auto& plan : plans) {
    auto stage = pipeline::loadStage(registry_, plan.stage);
    if (auto* error = std::get_if<sg::Diagnostic>(&stage)) return *error;
    steps.push_back(
        {std::get<sg::ref_ptr<pipeline::Stage>>(stage), plan.values, plan.inputs, plan.role});
  }
  steps[kLevelset].keepOutput = true;  // liver_mask.mha

  result_.outcome = pipeline::runGraph(steps, observer_, in_.keep);
  const auto& outcome = result_.outcome;
  result_.warnings = outcome.warnings;
  result_.totalMs = outcome.totalMs;
  if (outcome.cancelled) {
    result_.cancelled = true;
    return outcome.error;
  }
  if (in_.keep) {
    if (auto error = keepSteps(outcome, in_.out / "steps", registry_, ledger)) return error;
  }
  if (!outcome.ok()) {
    committed = in_.keep;  // the steps that ran, for a look at what went wrong
    return outcome.error;
  }
  if (auto stop = stopIfCancelled()) return stop;

  auto* scene = dynamic_cast<sg::Node*>(outcome.outputs[kScene].get());
  const sg::Geometry* geometry = scene ? firstGeometry(scene) : nullptr;
  if (!geometry) return sg::Diagnostic::inFile("scene", "the scene stage gave no geometry");
  auto* mask = dynamic_cast<pipeline::LabelVolume*>(outcome.outputs[kLevelset].get());
  if (!mask) return sg::Diagnostic::inFile("levelset", "the level set gave no mask");
  result_.scene = sg::ref_ptr<sg::Node>(scene);
  result_.mask = sg::ref_ptr<pipeline::LabelVolume>(mask);
  result_.triangles = double(geometry->triangleCount());
  result_.volumeMl = pipeline::enclosedVolumeMl(*geometry);

  if (auto error = writeScene(*scene, *geometry)) return error;
  if (auto stop = stopIfCancelled()) return stop;
  result_.maskFile = in_.out / "liver_mask.mha";
  if (auto error = pipeline::saveOutput(outcome.outputs[kLevelset], result_.maskFile, registry_)) {
    return error;
  }
  ledger.wrote(result_.maskFile);
  if (auto error = writeCase(*mask)) return error;
  if (auto stop = stopIfCancelled()) return stop;

  nlohmann::json report = makeReport();
  if (!in_.truth.empty()) {
    auto compared = pipeline::compareWithTruth(*geometry, in_.truth, registry_, observer_);
    if (auto stop = stopIfCancelled()) return stop;
    if (auto* error = std::get_if<sg::Diagnostic>(&compared)) return *error;
    report["truth"] = std::get<nlohmann::json>(compared);
  }
  if (auto stop = stopIfCancelled()) return stop;
  result_.reportFile = in_.out / "report.json";
  if (auto error = pipeline::writeTextFile(result_.reportFile, report.dump(2) + "\n")) {
    return error;
  }
  ledger.wrote(result_.reportFile);
  result_.report = std::move(report);
  return std::nullopt;
}

}  // namespace

std::optional<sg::Diagnostic> checkLiverJobInput(const LiverJobInput& input) {
  if (auto bad = checkShape(input)) return bad;
  return checkSourceFile(input);
}

LiverJobResult runLiverJob(const LiverJobInput& input, sg::Registry& registry,
                           pipeline::RunObserver& observer) {
  LiverJobResult result;
  Job job(input, registry, observer, result);
  try {
    result.error = job.run();
  } catch (const std::exception& e) {
    result.error = sg::Diagnostic::inFile("liver job", std::string("failed: ") + e.what());
  }
  if (result.error) {
    if (!job.committed) job.ledger.rollBack();
    result.scene = {};
    result.mask = {};
  }
  result.written = job.ledger.files();
  return result;
}

std::variant<LiverJobInput, sg::Diagnostic> liverJobForSeries(const fs::path& series,
                                                              const std::vector<glm::ivec3>& seeds,
                                                              double lower, double upper,
                                                              const fs::path& out) {
  LiverJobInput input;
  std::error_code ec;
  const bool folder = fs::is_directory(series, ec);
  if (!folder && !fs::is_regular_file(series, ec)) {
    return sg::Diagnostic::inFile(series.string(), "no such DICOM folder or volume file");
  }
  input.sourceStage = folder ? "dicom" : "volume";
  input.sourcePath = series.string();
  input.sourceValues = folder ? ParameterValues{{"folder", input.sourcePath}, {"series", ""}}
                              : ParameterValues{{"file", input.sourcePath}};
  input.seeds = seeds;
  input.lower = lower;
  input.upper = upper;
  input.out = out;
  if (auto bad = checkLiverJobInput(input)) return *bad;
  return input;
}

std::variant<LiverJobInput, std::string> liverJobFromRequest(
    const pipeline::SegmentationRequest& request, const fs::path& out) {
  auto resolved = pipeline::resolveSegmentation(request, "liver");
  if (auto* bad = std::get_if<std::string>(&resolved)) return *bad;
  const auto& source = std::get<pipeline::SegmentationSource>(resolved);
  LiverJobInput input;
  input.sourceStage = source.sourceStage;
  input.sourceValues = source.sourceValues;
  input.sourcePath = source.source;
  input.seeds = source.seeds;
  input.seedsMm = source.seedsMm;
  input.lower = source.lower;
  input.upper = source.upper;
  input.truth = source.truth;
  if (!source.preset.empty()) input.preset = source.preset;
  input.out = out;
  return input;
}

}  // namespace hes::liver
