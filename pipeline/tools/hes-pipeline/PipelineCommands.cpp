#include "PipelineCommands.h"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <system_error>

#include "Phantom.h"
#include "TerminalProgress.h"
#include "liver/MaskComparison.h"
#include "liver/OutputFiles.h"
#include "liver/ReferenceMask.h"
#include "pipeline/io/MetaImage.h"
#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Runner.h"

namespace hes::pipeline {
namespace {

namespace fs = std::filesystem;

int fail(const std::string& message) {
  std::fprintf(stderr, "hes-pipeline: %s\n", message.c_str());
  return 1;
}

std::vector<std::pair<std::string, std::string>> versions() {
  return {{"hes", HES_VERSION}};
}

// The parameters a source stage reads its input from: dicom's folder, volume's file.
constexpr const char* kInputParameters[] = {"folder", "file"};

struct LoadedChain {
  std::vector<sg::ref_ptr<Stage>> stages;
  std::vector<ParameterValues> parameters;
};

std::optional<sg::Diagnostic> load(sg::Registry& registry, const std::string& name,
                                   ParameterValues values, LoadedChain& chain) {
  auto stage = loadStage(registry, name);
  if (auto* error = std::get_if<sg::Diagnostic>(&stage)) return *error;
  chain.stages.push_back(std::get<sg::ref_ptr<Stage>>(stage));
  chain.parameters.push_back(std::move(values));
  return std::nullopt;
}

void printWarnings(const RunOutcome& outcome, bool quiet) {
  if (quiet) return;
  for (const auto& warning : outcome.warnings) {
    std::fprintf(stderr, "hes-pipeline: warning: %s\n", warning.format().c_str());
  }
}

// The report, with the comparison against the truth when there is one.
std::string segmentReport(const RunOutcome& outcome, const std::string& inputHash,
                          const LabelVolume* mask, const std::optional<MaskComparison>& compared) {
  auto report = nlohmann::json::parse(reportJson(outcome, inputHash, versions()));
  if (mask) report["volume_ml"] = maskVolumeMl(*mask);
  if (compared) {
    report["dice"] = compared->dice;
    report["truth_volume_ml"] = compared->truthVolumeMl;
  }
  return report.dump(2) + "\n";
}

}  // namespace

int listStages() {
  sg::Registry registry;
  const auto stages = loadAllStages(registry);
  if (stages.empty())
    return fail("no stage plugins found; searched:\n" + registry.describeSearch());
  for (const auto& stage : stages) {
    std::string inputs;
    for (auto type : stage->inputs())
      inputs += std::string(inputs.empty() ? "" : ", ") + toString(type);
    std::printf("%s: %s\n  %s -> %s\n", stage->name().c_str(), stage->description().c_str(),
                inputs.empty() ? "(no input)" : inputs.c_str(), toString(stage->output()));
    for (const auto& p : stage->parameters()) {
      const std::string value = p.required ? "required" : "default '" + p.defaultText + "'";
      std::printf("    %-20s %-10s %-18s %s\n", p.name.c_str(), toString(p.type), value.c_str(),
                  p.help.c_str());
    }
  }
  return 0;
}

int runPreset(const RunArguments& a) {
  auto read = readPreset(a.preset);
  if (auto* error = std::get_if<sg::Diagnostic>(&read)) return fail(error->format());
  auto steps = std::get<std::vector<ChainStep>>(read);
  sg::Registry registry;
  LoadedChain chain;
  for (const auto& step : steps) {
    if (auto error = load(registry, step.stage, step.parameters, chain))
      return fail(error->format());
    if (!step.save.empty()) {
      if (auto bad = checkWritable(step.save, chain.stages.back()->output(), registry)) {
        return fail(*bad);
      }
    }
  }
  if (!a.input.empty()) {
    // The parameter the first stage reads from, so one preset serves every case folder.
    std::string target;
    for (const auto& spec : chain.stages.front()->parameters()) {
      for (const char* name : kInputParameters) {
        if (spec.name == name) target = name;
      }
    }
    if (target.empty()) {
      return fail("--input: the first stage, '" + steps.front().stage +
                  "', reads no folder or file");
    }
    chain.parameters.front()[target] = a.input;
  }
  std::vector<fs::path> inputs{a.preset};
  for (const auto& values : chain.parameters) {
    for (const char* key : kInputParameters) {
      if (auto found = values.find(key); found != values.end()) inputs.emplace_back(found->second);
    }
  }
  if (!a.keep.empty()) {
    if (auto bad = prepareKeepFolder(a.keep)) return fail(*bad);
  }
  TerminalProgress progress(a.quiet);
  RunOutcome outcome = runChain(chain.stages, chain.parameters, {}, progress);
  printWarnings(outcome, a.quiet);
  std::vector<fs::path> written;
  // The stages that ran are kept even when a later one failed: that is when they are looked at.
  if (!a.keep.empty()) {
    if (auto error = keepOutputs(outcome, a.keep, registry, written)) return fail(error->format());
  }
  if (!outcome.ok()) return fail(outcome.error->format());
  for (std::size_t n = 0; n < steps.size(); ++n) {
    if (steps[n].save.empty()) continue;
    if (auto error = saveOutput(outcome.outputs[n], steps[n].save, registry)) {
      removeQuietly(written);
      return fail(error->format());
    }
    written.emplace_back(steps[n].save);
  }
  if (!a.report.empty()) {
    if (auto error = writeTextFile(a.report, reportJson(outcome, hashInputs(inputs), versions()))) {
      removeQuietly(written);
      return fail(error->format());
    }
  }
  return 0;
}

int segment(SegmentArguments a) {
  auto resolved = resolveSegmentation(a, "segment");
  if (auto* bad = std::get_if<std::string>(&resolved)) return fail(*bad);
  const SegmentationSource input = std::get<SegmentationSource>(resolved);
  a.truth = input.truth;
  const std::string& source = input.source;
  sg::Registry registry;
  if (auto bad = checkWritable(a.out, DataType::LabelVolume, registry)) return fail(*bad);
  if (!a.mesh.empty()) {
    if (auto bad = checkWritable(a.mesh, DataType::SurfaceMesh, registry)) return fail(*bad);
  }
  // The truth is read first: a bad path should not cost a whole segmentation.
  sg::ref_ptr<LabelVolume> truth;
  if (!a.truth.empty()) {
    auto read = readReferenceMask(a.truth, registry);
    if (auto* error = std::get_if<sg::Diagnostic>(&read)) return fail(error->format());
    truth = std::get<sg::ref_ptr<LabelVolume>>(read);
  }
  if (!a.keep.empty()) {
    if (auto bad = prepareKeepFolder(a.keep)) return fail(*bad);
  }

  LoadedChain chain;
  if (auto error = load(registry, input.sourceStage, input.sourceValues, chain)) {
    return fail(error->format());
  }
  if (auto error = load(registry, "levelset", input.levelsetValues, chain)) {
    return fail(error->format());
  }
  const std::size_t maskIndex = chain.stages.size() - 1;
  if (!a.mesh.empty()) {
    if (auto error = load(registry, "surface", {}, chain)) return fail(error->format());
  }

  TerminalProgress progress(a.quiet);
  RunOutcome outcome = runChain(chain.stages, chain.parameters, {}, progress);
  printWarnings(outcome, a.quiet);
  std::vector<fs::path> written;
  if (!a.keep.empty()) {
    if (auto error = keepOutputs(outcome, a.keep, registry, written)) return fail(error->format());
  }
  if (!outcome.ok()) return fail(outcome.error->format());
  const auto* mask = dynamic_cast<const LabelVolume*>(outcome.outputs[maskIndex].get());
  std::optional<MaskComparison> compared;
  if (truth && mask) {
    auto result = compareMasks(*mask, *truth, a.truth);
    if (auto* error = std::get_if<sg::Diagnostic>(&result)) return fail(error->format());
    compared = std::get<MaskComparison>(result);
  }
  if (auto error = saveOutput(outcome.outputs[maskIndex], a.out, registry)) {
    return fail(error->format());
  }
  std::vector<fs::path> outputs{a.out};
  if (!a.mesh.empty()) {
    if (auto error = saveOutput(outcome.outputs.back(), a.mesh, registry)) {
      removeQuietly(outputs);
      return fail(error->format());
    }
    outputs.emplace_back(a.mesh);
  }
  if (!a.report.empty()) {
    const std::string text = segmentReport(outcome, hashInputs({source}), mask, compared);
    if (auto error = writeTextFile(a.report, text)) {
      removeQuietly(outputs);
      return fail(error->format());
    }
  }
  if (compared) {
    std::printf("Dice %.4f against %s; volume %.1f ml, truth %.1f ml\n", compared->dice,
                a.truth.c_str(), compared->volumeMl, compared->truthVolumeMl);
  }
  return 0;
}

int makePhantom(const PhantomArguments& a) {
  const fs::path out = a.out;
  std::error_code ec;
  const bool existed = fs::exists(out, ec);
  if (existed && !fs::is_directory(out, ec)) {
    return fail(a.out + ": exists and is not a folder");
  }
  if (existed && !fs::is_empty(out, ec)) {
    return fail(a.out + ": exists and is not empty; give a new or an empty folder");
  }
  PhantomOptions options;
  options.seed = a.seed;
  const Phantom phantom = generatePhantom(options);
  if (auto error = writePhantomCase(phantom, out)) {
    // Nothing half-written stays: the folder was empty or absent before.
    if (existed) {
      for (const auto& entry : fs::directory_iterator(out, ec))
        fs::remove_all(entry.path(), ec);
    } else {
      fs::remove_all(out, ec);
    }
    return fail(error->format());
  }
  const auto& g = phantom.image->geometry;
  std::printf("Wrote %s: %d x %d x %d voxels of %g x %g x %g mm, window [%g, %g], seeds %s\n",
              a.out.c_str(), g.dims.x, g.dims.y, g.dims.z, g.spacing.x, g.spacing.y, g.spacing.z,
              phantom.lower, phantom.upper, formatIVec3List(phantom.seeds).c_str());
  std::printf("Segment it with: hes-pipeline segment --case %s --out liver_mask.mha\n",
              a.out.c_str());
  return 0;
}

}  // namespace hes::pipeline
