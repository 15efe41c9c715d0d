// hes-pipeline liver: the paper's whole pipeline in one command, from a DICOM series (or a
// MetaImage volume) and three seeds to a textured, lit, touchable liver scene.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <system_error>

#include "LiverPreset.h"
#include "OutputFiles.h"
#include "PipelineCommands.h"
#include "SegmentationSource.h"
#include "TerminalProgress.h"
#include "pipeline/io/MetaImage.h"
#include "pipeline/mesh/SurfaceDistance.h"
#include "pipeline/mesh/SurfaceMeshGeometry.h"
#include "pipeline/stage/StageGraph.h"
#include "pipeline/texture/TextureSet.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"

namespace hes::pipeline {
namespace {

namespace fs = std::filesystem;

int fail(const std::string& message) {
  std::fprintf(stderr, "hes-pipeline: %s\n", message.c_str());
  return 1;
}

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

double volumeMl(const sg::Geometry& geometry) {
  double volume = 0.0;
  for (const auto& set : geometry.primitives) {
    sg::forEachTriangle(set, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      const glm::dvec3 p(geometry.vertices[a]), q(geometry.vertices[b]), r(geometry.vertices[c]);
      volume += glm::dot(p, glm::cross(q, r)) / 6.0;
    });
  }
  return volume / 1000.0;
}

struct SilentProgress : ProgressSink {
  void progress(double) override {}
};

double countOf(const StageRecord& record, const std::string& key) {
  for (const auto& [name, value] : record.counts) {
    if (name == key) return value;
  }
  return -1.0;
}

// Each step's output in OUTDIR/steps/NN-stage[-role].mha or .ply, for a look at the
// intermediates (ITK-SNAP, 3D Slicer, MeshLab).
std::optional<sg::Diagnostic> keepSteps(const RunOutcome& outcome, const fs::path& folder,
                                        sg::Registry& registry, std::vector<fs::path>& written) {
  for (std::size_t n = 0; n < outcome.outputs.size(); ++n) {
    const auto* object = outcome.outputs[n].get();
    const bool volume =
        dynamic_cast<const ImageVolume*>(object) || dynamic_cast<const LabelVolume*>(object);
    const bool mesh = dynamic_cast<const SurfaceMesh*>(object) != nullptr;
    if (!volume && !mesh) continue;  // the textures and the scene are the command's outputs
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "%02zu-", n + 1);
    std::string name = prefix + outcome.stages[n].name;
    if (!outcome.stages[n].role.empty()) name += "-" + outcome.stages[n].role;
    const fs::path file = folder / (name + (volume ? ".mha" : ".ply"));
    if (auto error = saveOutput(outcome.outputs[n], file, registry)) return error;
    written.push_back(file);
  }
  return std::nullopt;
}

// The final mesh against the expert's: the mean distance of its surface to the marching cubes
// surface of the reference mask, and both volumes.
std::variant<nlohmann::json, sg::Diagnostic> compareWithTruth(const sg::Geometry& geometry,
                                                              const std::string& truthPath,
                                                              sg::Registry& registry) {
  auto read = readReferenceMask(truthPath, registry);
  if (auto* error = std::get_if<sg::Diagnostic>(&read)) return *error;
  auto surfaceStage = loadStage(registry, "surface");
  if (auto* error = std::get_if<sg::Diagnostic>(&surfaceStage)) return *error;
  auto& stage = *std::get<sg::ref_ptr<Stage>>(surfaceStage);
  auto values = stage.resolve({});
  if (auto* error = std::get_if<sg::Diagnostic>(&values)) return *error;
  SilentProgress silent;
  StageResult result = stage.run({std::get<sg::ref_ptr<LabelVolume>>(read)},
                                 std::get<ParameterValues>(values), silent);
  if (result.error) return *result.error;
  const auto& truth = dynamic_cast<const SurfaceMesh&>(*result.output);
  const SurfaceDistance distance = surfaceDistance(geometry, truth.mesh);
  const double truthMl = enclosedVolumeMl(truth.mesh), ml = volumeMl(geometry);
  return nlohmann::json{{"file", truthPath},
                        {"mean_distance_mm", distance.mean},
                        {"p95_distance_mm", distance.p95},
                        {"max_distance_mm", distance.max},
                        {"volume_ml", truthMl},
                        {"volume_change_percent", 100.0 * (ml - truthMl) / truthMl}};
}

}  // namespace

int liver(LiverArguments a) {
  auto resolved = resolveSegmentation(a.input, "liver");
  if (auto* bad = std::get_if<std::string>(&resolved)) return fail(*bad);
  SegmentationSource input = std::get<SegmentationSource>(resolved);
  if (a.noTruth) input.truth.clear();
  std::error_code missing;
  if (!input.truth.empty() && !fs::exists(input.truth, missing)) {
    return fail(input.truth + ": no such reference mask");  // before the run, not after it
  }
  auto presetLoaded = loadLiverPreset(a.preset, fs::path());
  if (auto* error = std::get_if<sg::Diagnostic>(&presetLoaded)) return fail(error->format());
  const LiverPreset preset = std::get<LiverPreset>(presetLoaded);

  const fs::path out = a.out;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out, ec)) return fail(a.out + ": cannot make the output folder");

  sg::Registry registry;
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
  for (const auto& [key, value] : input.levelsetValues)
    levelset[key] = value;  // the command line (or the case) wins over the preset
  std::vector<Plan> plans(kStepCount);
  plans[kSource] = {input.sourceStage, {}, input.sourceValues, ""};
  plans[kLevelset] = {"levelset", {kSource}, levelset, ""};
  plans[kSurface] = {"surface", {kLevelset}, presetValues("surface"), ""};
  plans[kSmooth] = {"smooth", {kSurface}, presetValues("smooth"), ""};
  plans[kDecimateHpm] = {"decimate", {kSmooth}, presetValues("decimate_hpm"), "hpm"};
  plans[kDecimateLpm] = {"decimate", {kSmooth}, presetValues("decimate_lpm"), "lpm"};
  plans[kUv] = {"uv", {kDecimateHpm, kDecimateLpm}, presetValues("uv"), ""};
  plans[kTexture] = {"texture", {}, presetValues("texture"), ""};
  plans[kScene] = {"scene", {kUv, kTexture}, presetValues("scene"), ""};
  std::vector<GraphStep> steps;
  for (const auto& plan : plans) {
    auto stage = loadStage(registry, plan.stage);
    if (auto* error = std::get_if<sg::Diagnostic>(&stage)) return fail(error->format());
    steps.push_back({std::get<sg::ref_ptr<Stage>>(stage), plan.values, plan.inputs, plan.role});
  }

  TerminalProgress progress(a.input.quiet);
  RunOutcome outcome = runGraph(steps, progress, a.keep);
  if (!a.input.quiet) {
    for (const auto& warning : outcome.warnings)
      std::fprintf(stderr, "hes-pipeline: warning: %s\n", warning.format().c_str());
  }
  std::vector<fs::path> written;
  if (a.keep) {
    if (auto error = keepSteps(outcome, out / "steps", registry, written)) {
      return fail(error->format());
    }
  }
  if (!outcome.ok()) return fail(outcome.error->format());

  const auto* scene = dynamic_cast<const sg::Node*>(outcome.outputs[kScene].get());
  const sg::Geometry* geometry = scene ? firstGeometry(scene) : nullptr;
  if (!geometry) return fail("the scene stage gave no geometry");
  // The scene first: it saves the two textures beside itself, named by the texture stage.
  sg::Options sceneOptions;
  sceneOptions.set("osgt.writeImages", "true");
  const fs::path sceneFile = out / "liver.osgt";
  auto sceneWritten = registry.writeNode(*scene, sceneFile, sceneOptions);
  if (!sceneWritten.ok()) return fail(sceneWritten.message());
  written.push_back(sceneFile);
  if (geometry->stateSet) {
    for (const auto& [unit, texture] : geometry->stateSet->textures) {
      if (texture.image && !texture.image->fileName.empty()) {
        written.push_back(out / texture.image->fileName);
      }
    }
  }
  const fs::path plyFile = out / "liver.ply";
  auto plyWritten = registry.writeNode(*geometry, plyFile);
  if (!plyWritten.ok()) {
    removeQuietly(written);
    return fail(plyWritten.message());
  }
  written.push_back(plyFile);

  auto report = nlohmann::json::parse(
      reportJson(outcome, hashInputs({input.source}), {{"hes", HES_VERSION}}));
  report["preset"] = preset.name;
  report["volume_ml"] = volumeMl(*geometry);
  report["triangles"] = {{"first_mesh", countOf(outcome.stages[kSurface], "triangles")},
                         {"hpm", countOf(outcome.stages[kDecimateHpm], "triangles_out")},
                         {"lpm", countOf(outcome.stages[kDecimateLpm], "triangles_out")}};
  const auto& uv = outcome.stages[kUv];
  report["texture"] = {{"degenerate_uv_triangles", countOf(uv, "degenerate_uv_triangles")},
                       {"stretch_median", countOf(uv, "stretch_median")},
                       {"stretch_p95", countOf(uv, "stretch_p95")},
                       {"seam_discontinuities", countOf(uv, "seam_discontinuities")}};
  nlohmann::json files = nlohmann::json::array();
  for (const auto& file : written)
    files.push_back(fs::relative(file, out, ec).generic_string());
  report["outputs"] = files;
  if (!input.truth.empty()) {
    auto compared = compareWithTruth(*geometry, input.truth, registry);
    if (auto* error = std::get_if<sg::Diagnostic>(&compared)) {
      removeQuietly(written);
      return fail(error->format());
    }
    report["truth"] = std::get<nlohmann::json>(compared);
  }
  const fs::path reportFile = out / "report.json";
  if (auto error = writeTextFile(reportFile, report.dump(2) + "\n")) {
    removeQuietly(written);
    return fail(error->format());
  }
  std::printf(
      "Wrote %s: liver.osgt, liver.ply, the textures and report.json; %.0f triangles, "
      "%.1f ml, in %.0f ms\n",
      a.out.c_str(), double(geometry->triangleCount()), double(report["volume_ml"]),
      outcome.totalMs);
  if (report.contains("truth")) {
    const auto& t = report["truth"];
    std::printf(
        "Against %s: mean distance %.2f mm (95%% within %.2f mm), volume %.1f ml (%+.1f%%)\n",
        input.truth.c_str(), double(t["mean_distance_mm"]), double(t["p95_distance_mm"]),
        double(t["volume_ml"]), double(t["volume_change_percent"]));
  }
  return 0;
}

}  // namespace hes::pipeline
