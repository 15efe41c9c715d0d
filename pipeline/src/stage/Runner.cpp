#include "pipeline/stage/Runner.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <system_error>

#include "pipeline/mesh/SurfaceMesh.h"
#include "pipeline/texture/TextureSet.h"
#include "pipeline/volume/Volume.h"
#include "sg/io/FileIO.h"
#include "sg/nodes/Node.h"

namespace hes::pipeline {
namespace {

using Json = nlohmann::json;

// A JSON parameter value as the text the stage parses; seeds arrive as [[i,j,k], ...].
std::optional<std::string> valueText(const Json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  if (value.is_number()) {
    std::ostringstream out;
    out.precision(17);
    out << value.get<double>();
    return out.str();
  }
  if (value.is_array()) {
    std::string out;
    for (const auto& item : value) {
      if (!item.is_array() || item.size() != 3) return std::nullopt;
      if (!out.empty()) out += ';';
      for (std::size_t n = 0; n < 3; ++n) {
        if (!item[n].is_number_integer()) return std::nullopt;
        out += (n ? "," : "") + std::to_string(item[n].get<long long>());
      }
    }
    return out;
  }
  return std::nullopt;
}

bool hasType(const sg::Object* object, DataType type) {
  switch (type) {
    case DataType::ImageVolume:
      return dynamic_cast<const ImageVolume*>(object) != nullptr;
    case DataType::LabelVolume:
      return dynamic_cast<const LabelVolume*>(object) != nullptr;
    case DataType::SurfaceMesh:
      return dynamic_cast<const SurfaceMesh*>(object) != nullptr;
    case DataType::TextureSet:
      return dynamic_cast<const TextureSet*>(object) != nullptr;
    case DataType::Scene:
      return dynamic_cast<const sg::Node*>(object) != nullptr;
  }
  return false;
}

std::optional<DataType> typeOf(const sg::Object* object) {
  for (auto type : {DataType::ImageVolume, DataType::LabelVolume, DataType::SurfaceMesh,
                    DataType::TextureSet, DataType::Scene}) {
    if (hasType(object, type)) return type;
  }
  return std::nullopt;
}

void hashBytes(std::uint64_t& hash, const std::string& bytes) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
}

}  // namespace

sg::Diagnostic cancelledError(const std::string& where) {
  return sg::Diagnostic::inFile(where, "the run was cancelled");
}

bool holdsType(const sg::Object* object, DataType type) {
  return hasType(object, type);
}

std::variant<std::vector<ChainStep>, sg::Diagnostic> readPreset(const std::filesystem::path& file) {
  const std::string where = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) return sg::Diagnostic::inFile(where, "cannot open the preset");
  Json root;
  try {
    root = Json::parse(in);
  } catch (const Json::parse_error& e) {
    // nlohmann reports a byte offset; that is where the text went wrong.
    return sg::Diagnostic::atByte(where, static_cast<std::int64_t>(e.byte), e.what());
  }
  if (!root.is_object() || !root.contains("stages") || !root["stages"].is_array() ||
      root["stages"].empty()) {
    return sg::Diagnostic::inFile(where, "a preset is {\"stages\": [{\"stage\": NAME, ...}, ...]}");
  }
  std::vector<ChainStep> steps;
  for (std::size_t n = 0; n < root["stages"].size(); ++n) {
    const Json& item = root["stages"][n];
    const std::string at = "stages[" + std::to_string(n) + "]";
    if (!item.is_object() || !item.contains("stage") || !item["stage"].is_string()) {
      return sg::Diagnostic::inFile(where, at + " needs a \"stage\" name");
    }
    ChainStep step;
    step.stage = item["stage"].get<std::string>();
    if (item.contains("save")) {
      if (!item["save"].is_string()) return sg::Diagnostic::inFile(where, at + ".save: a path");
      step.save = item["save"].get<std::string>();
    }
    if (item.contains("parameters")) {
      if (!item["parameters"].is_object()) {
        return sg::Diagnostic::inFile(where, at + ".parameters must be an object");
      }
      for (const auto& [key, value] : item["parameters"].items()) {
        auto text = valueText(value);
        if (!text) {
          return sg::Diagnostic::inFile(
              where, at + ".parameters." + key + ": a string, number, boolean or [[i,j,k],...]");
        }
        step.parameters[key] = *text;
      }
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

std::variant<sg::ref_ptr<Stage>, sg::Diagnostic> loadStage(sg::Registry& registry,
                                                           const std::string& name) {
  const sg::PluginRecord* record = registry.findPlugin(HES_PLUGIN_STAGE, name);
  if (!record || !record->create) {
    std::string known;
    for (const auto& r : registry.knownPlugins()) {
      if (r.kind == HES_PLUGIN_STAGE) known += (known.empty() ? "" : ", ") + r.name;
    }
    return sg::Diagnostic::inFile(name, "no stage named '" + name + "' (stages: " +
                                            (known.empty() ? "none found" : known) + ")");
  }
  sg::Object* object = record->create();
  // Held at once so that an object of the wrong class is still freed.
  sg::ref_ptr<sg::Object> held(object);
  auto* stage = dynamic_cast<Stage*>(object);
  if (!stage) {
    return sg::Diagnostic::inFile(record->path.string(),
                                  "the plugin for stage '" + name + "' did not make a stage");
  }
  return sg::ref_ptr<Stage>(stage);
}

std::vector<sg::ref_ptr<Stage>> loadAllStages(sg::Registry& registry) {
  std::set<std::string> names;
  for (const auto& record : registry.knownPlugins()) {
    if (record.kind == HES_PLUGIN_STAGE) {
      for (const auto& handled : record.handles)
        names.insert(handled);
    }
  }
  std::vector<sg::ref_ptr<Stage>> stages;
  for (const auto& name : names) {
    auto loaded = loadStage(registry, name);
    if (auto* stage = std::get_if<sg::ref_ptr<Stage>>(&loaded)) stages.push_back(*stage);
  }
  return stages;
}

std::optional<sg::Diagnostic> checkChain(const std::vector<sg::ref_ptr<Stage>>& stages,
                                         std::optional<DataType> initial) {
  if (stages.empty()) return sg::Diagnostic::inFile("pipeline", "the chain has no stages");
  std::optional<DataType> previous = initial;
  for (std::size_t n = 0; n < stages.size(); ++n) {
    const auto inputs = stages[n]->inputs();
    const std::string which = "stage " + std::to_string(n + 1) + " '" + stages[n]->name() + "'";
    if (inputs.size() > 1) {
      return sg::Diagnostic::inFile("pipeline", which + " takes several inputs; a chain gives one");
    }
    if (inputs.empty() && previous && n > 0) {
      return sg::Diagnostic::inFile("pipeline",
                                    which + " takes no input, but the stage before it gives a " +
                                        std::string(toString(*previous)));
    }
    if (!inputs.empty() && !previous) {
      return sg::Diagnostic::inFile("pipeline", which + " needs an input of type " +
                                                    toString(inputs[0]) +
                                                    " but nothing comes before it");
    }
    if (!inputs.empty() && inputs[0] != *previous) {
      return sg::Diagnostic::inFile("pipeline", which + " needs an input of type " +
                                                    std::string(toString(inputs[0])) +
                                                    " but gets a " + toString(*previous));
    }
    previous = stages[n]->output();
  }
  return std::nullopt;
}

RunOutcome runChain(const std::vector<sg::ref_ptr<Stage>>& stages,
                    const std::vector<ParameterValues>& parameters, sg::ref_ptr<sg::Object> initial,
                    RunObserver& observer) {
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  RunOutcome outcome;
  const auto start = Clock::now();
  std::optional<DataType> initialType;
  if (initial) {
    initialType = typeOf(initial.get());
    if (!initialType) {
      outcome.error = sg::Diagnostic::inFile("pipeline", "the input is no pipeline data type");
      return outcome;
    }
  }
  if (auto error = checkChain(stages, initialType)) {
    outcome.error = error;
    return outcome;
  }
  if (parameters.size() != stages.size()) {
    outcome.error = sg::Diagnostic::inFile("pipeline", "one parameter set per stage is needed");
    return outcome;
  }
  // Every stage's parameters are checked before the first one runs, so a typo in the last
  // stage does not cost a long first stage.
  std::vector<ParameterValues> resolved;
  for (std::size_t n = 0; n < stages.size(); ++n) {
    auto values = stages[n]->resolve(parameters[n]);
    if (auto* error = std::get_if<sg::Diagnostic>(&values)) {
      outcome.error = *error;
      return outcome;
    }
    resolved.push_back(std::get<ParameterValues>(values));
  }
  sg::ref_ptr<sg::Object> current = initial;
  for (std::size_t n = 0; n < stages.size(); ++n) {
    Stage& stage = *stages[n];
    if (observer.cancelled()) {
      outcome.error =
          cancelledError("before stage " + std::to_string(n + 1) + " '" + stage.name() + "'");
      outcome.cancelled = true;
      break;
    }
    observer.stageStarted(n, stages.size(), stage.name());
    const auto t0 = Clock::now();
    StageInputs inputs;
    if (!stage.inputs().empty()) inputs.push_back(current);
    StageResult result;
    try {
      result = stage.run(inputs, resolved[n], observer);
    } catch (const std::exception& e) {
      result.error = sg::Diagnostic::inFile(stage.name(), std::string("failed: ") + e.what());
    }
    const double took = ms(t0, Clock::now());
    if (!result.error && (!result.output || !hasType(result.output.get(), stage.output()))) {
      result.error = sg::Diagnostic::inFile(
          stage.name(), "the stage gave no " + std::string(toString(stage.output())));
    }
    observer.stageFinished(n, stage.name(), took, !result.error);
    outcome.warnings.insert(outcome.warnings.end(), result.warnings.begin(), result.warnings.end());
    outcome.stages.push_back({stage.name(), took, result.counts, resolved[n], ""});
    if (result.error) {
      // A stage that stopped because it was asked to reports it the same way as the runner.
      outcome.cancelled = observer.cancelled();
      outcome.error = outcome.cancelled ? cancelledError(stage.name()) : result.error;
      break;
    }
    current = result.output;
    outcome.outputs.push_back(current);
  }
  outcome.totalMs = ms(start, Clock::now());
  return outcome;
}

std::string hashInputs(const std::vector<std::filesystem::path>& inputs) {
  namespace fs = std::filesystem;
  std::uint64_t hash = 14695981039346656037ull;
  for (const auto& input : inputs) {
    std::error_code ec;
    std::vector<std::pair<std::string, std::uintmax_t>> files;
    if (fs::is_directory(input, ec)) {
      for (fs::recursive_directory_iterator it(input, ec), end; !ec && it != end;
           it.increment(ec)) {
        if (it->is_regular_file(ec)) {
          files.emplace_back(fs::relative(it->path(), input, ec).generic_string(),
                             it->file_size(ec));
        }
      }
    } else {
      files.emplace_back(input.filename().string(), fs::file_size(input, ec));
    }
    std::sort(files.begin(), files.end());
    for (const auto& [name, size] : files)
      hashBytes(hash, name + '\n' + std::to_string(size) + '\n');
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string reportJson(const RunOutcome& outcome, const std::string& inputHash,
                       const std::vector<std::pair<std::string, std::string>>& versions) {
  Json report;
  report["ok"] = outcome.ok();
  report["total_ms"] = outcome.totalMs;
  report["input_hash"] = inputHash;
  Json versionObject = Json::object();
  for (const auto& [component, version] : versions)
    versionObject[component] = version;
  report["versions"] = versionObject;
  Json stageList = Json::array();
  for (const auto& stage : outcome.stages) {
    Json counts = Json::object();
    for (const auto& [key, value] : stage.counts)
      counts[key] = value;
    Json parameters = Json::object();
    for (const auto& [key, value] : stage.parameters)
      parameters[key] = value;
    Json entry = {
        {"name", stage.name}, {"ms", stage.ms}, {"counts", counts}, {"parameters", parameters}};
    if (!stage.role.empty()) entry["role"] = stage.role;
    stageList.push_back(entry);
  }
  report["stages"] = stageList;
  if (outcome.error) report["error"] = outcome.error->format();
  return report.dump(2) + "\n";
}

std::optional<sg::Diagnostic> writeTextFile(const std::filesystem::path& file,
                                            const std::string& text) {
  const auto temporary = sg::temporarySibling(file);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(temporary, ec);
      return sg::Diagnostic::inFile(file.string(), "cannot write");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    return sg::Diagnostic::inFile(file.string(), "cannot write: " + ec.message());
  }
  return std::nullopt;
}

}  // namespace hes::pipeline
