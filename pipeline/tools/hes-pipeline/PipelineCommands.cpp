#include "PipelineCommands.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "TerminalProgress.h"
#include "pipeline/io/MetaImage.h"
#include "pipeline/mesh/SurfaceMeshGeometry.h"
#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Runner.h"

namespace hes::pipeline {
namespace {

// The shortest text that reads back as the same double, so the report shows 593.2, not
// 593.20000000000005.
std::string shortest(double value) {
  char text[32];
  auto [end, ec] = std::to_chars(text, text + sizeof text, value);
  return ec == std::errc() ? std::string(text, end) : std::to_string(value);
}

int fail(const std::string& message) {
  std::fprintf(stderr, "hes-pipeline: %s\n", message.c_str());
  return 1;
}

std::vector<std::pair<std::string, std::string>> versions() {
  return {{"hes", HES_VERSION}};
}

// A stage's output to the file its extension names: volumes as MetaImage, meshes through the
// registry's writers. Both write through a temporary sibling, so a failure leaves no file.
std::optional<sg::Diagnostic> save(const sg::ref_ptr<sg::Object>& object,
                                   const std::filesystem::path& file, sg::Registry& registry) {
  if (const auto* mask = dynamic_cast<const LabelVolume*>(object.get())) {
    return writeMetaImage(*mask, file);
  }
  if (const auto* image = dynamic_cast<const ImageVolume*>(object.get())) {
    return writeMetaImage(*image, file);
  }
  if (const auto* mesh = dynamic_cast<const SurfaceMesh*>(object.get())) {
    auto written = registry.writeNode(*toGeometry(*mesh), file);
    if (!written.ok()) return written.error();
    return std::nullopt;
  }
  return sg::Diagnostic::inFile(file.string(), "nothing to write");
}

// Refuses an output whose format nothing writes before a long run, not after it.
std::optional<std::string> checkWritable(const std::filesystem::path& file, DataType type,
                                         sg::Registry& registry) {
  const std::string extension = file.extension().string();
  if (type == DataType::SurfaceMesh) {
    const std::string bare = extension.empty() ? "" : extension.substr(1);
    if (!registry.findReaderWriter(bare, true, false)) {
      return file.string() + ": no mesh writer for '" + extension + "'";
    }
  } else if (extension != ".mha" && extension != ".mhd") {
    return file.string() + ": volumes are written as .mha or .mhd";
  }
  return std::nullopt;
}

void removeQuietly(const std::vector<std::filesystem::path>& files) {
  for (const auto& file : files) {
    std::error_code ec;
    std::filesystem::remove(file, ec);
  }
}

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

int runPreset(const std::string& preset, const std::string& report, bool quiet) {
  auto steps = readPreset(preset);
  if (auto* error = std::get_if<sg::Diagnostic>(&steps)) return fail(error->format());
  sg::Registry registry;
  LoadedChain chain;
  std::vector<std::filesystem::path> inputs{preset};
  for (const auto& step : std::get<std::vector<ChainStep>>(steps)) {
    if (auto error = load(registry, step.stage, step.parameters, chain))
      return fail(error->format());
    if (!step.save.empty()) {
      if (auto bad = checkWritable(step.save, chain.stages.back()->output(), registry)) {
        return fail(*bad);
      }
    }
    for (const char* key : {"folder", "volume"}) {
      if (auto found = step.parameters.find(key); found != step.parameters.end()) {
        inputs.emplace_back(found->second);
      }
    }
  }
  TerminalProgress progress(quiet);
  RunOutcome outcome = runChain(chain.stages, chain.parameters, {}, progress);
  printWarnings(outcome, quiet);
  if (!outcome.ok()) return fail(outcome.error->format());
  std::vector<std::filesystem::path> written;
  const auto& list = std::get<std::vector<ChainStep>>(steps);
  for (std::size_t n = 0; n < list.size(); ++n) {
    if (list[n].save.empty()) continue;
    if (auto error = save(outcome.outputs[n], list[n].save, registry)) {
      removeQuietly(written);
      return fail(error->format());
    }
    written.emplace_back(list[n].save);
  }
  if (!report.empty()) {
    if (auto error = writeTextFile(report, reportJson(outcome, hashInputs(inputs), versions()))) {
      removeQuietly(written);
      return fail(error->format());
    }
  }
  return 0;
}

int segment(const SegmentArguments& a) {
  const bool inMm = !a.seedsMm.empty();
  const auto& seedTexts = inMm ? a.seedsMm : a.seeds;
  if (seedTexts.size() != 3) {
    return fail("segment needs three seeds (--seed i,j,k or --seed-mm x,y,z, three times); got " +
                std::to_string(seedTexts.size()));
  }
  std::string seeds;
  for (const auto& text : seedTexts) {
    const bool good = inMm ? parseDVec3List(text).has_value() && parseDVec3List(text)->size() == 1
                           : parseIVec3List(text).has_value() && parseIVec3List(text)->size() == 1;
    if (!good) return fail("bad seed '" + text + "': three numbers separated by commas");
    seeds += (seeds.empty() ? "" : ";") + text;
  }
  if (!(a.lower < a.upper)) {
    return fail("--lower (" + std::to_string(a.lower) + ") must be below --upper (" +
                std::to_string(a.upper) + ")");
  }
  const std::string source = a.dicom.empty() ? a.volume : a.dicom;
  std::error_code ec;
  if (!a.dicom.empty() && !std::filesystem::is_directory(a.dicom, ec)) {
    return fail(a.dicom + ": no such folder");
  }
  sg::Registry registry;
  if (auto bad = checkWritable(a.out, DataType::LabelVolume, registry)) return fail(*bad);
  if (!a.mesh.empty()) {
    if (auto bad = checkWritable(a.mesh, DataType::SurfaceMesh, registry)) return fail(*bad);
  }

  LoadedChain chain;
  sg::ref_ptr<sg::Object> initial;
  if (!a.dicom.empty()) {
    if (auto error = load(registry, "dicom", {{"folder", a.dicom}, {"series", a.series}}, chain)) {
      return fail(error->format());
    }
  } else {
    auto read = readImageVolume(a.volume);
    if (auto* error = std::get_if<sg::Diagnostic>(&read)) return fail(error->format());
    initial = std::get<sg::ref_ptr<ImageVolume>>(read);
  }
  ParameterValues levelset{{inMm ? "seeds_mm" : "seeds", seeds}};
  levelset["lower"] = shortest(a.lower);
  levelset["upper"] = shortest(a.upper);
  if (auto error = load(registry, "levelset", levelset, chain)) return fail(error->format());
  const std::size_t maskIndex = chain.stages.size() - 1;
  if (!a.mesh.empty()) {
    if (auto error = load(registry, "surface", {}, chain)) return fail(error->format());
  }

  TerminalProgress progress(a.quiet);
  RunOutcome outcome = runChain(chain.stages, chain.parameters, initial, progress);
  printWarnings(outcome, a.quiet);
  if (!outcome.ok()) return fail(outcome.error->format());
  std::vector<std::filesystem::path> written;
  if (auto error = save(outcome.outputs[maskIndex], a.out, registry)) return fail(error->format());
  written.emplace_back(a.out);
  if (!a.mesh.empty()) {
    if (auto error = save(outcome.outputs.back(), a.mesh, registry)) {
      removeQuietly(written);
      return fail(error->format());
    }
    written.emplace_back(a.mesh);
  }
  if (!a.report.empty()) {
    if (auto error =
            writeTextFile(a.report, reportJson(outcome, hashInputs({source}), versions()))) {
      removeQuietly(written);
      return fail(error->format());
    }
  }
  return 0;
}

}  // namespace hes::pipeline
