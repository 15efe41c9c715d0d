#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "pipeline/stage/Stage.h"
#include "sg/io/Registry.h"

namespace hes::pipeline {

// One step of a chain as a preset names it. `save`, when set, is where the runner's caller
// writes the step's output (a .mha for volumes, any mesh format the registry writes for meshes).
struct ChainStep {
  std::string stage;
  ParameterValues parameters;
  std::string save;
};

// Reads `{"stages":[{"stage":"dicom","parameters":{...},"save":"out.mha"}, ...]}`. Parameter
// values may be JSON strings, numbers, booleans or (for seeds) arrays of [i,j,k].
std::variant<std::vector<ChainStep>, sg::Diagnostic> readPreset(const std::filesystem::path& file);

// The stage plugin of that name (HES_PLUGIN_STAGE), freshly made; an unknown name is an error
// that lists the stages there are.
std::variant<sg::ref_ptr<Stage>, sg::Diagnostic> loadStage(sg::Registry& registry,
                                                           const std::string& name);
// Whether the object is data of that type (the runner's check of what a stage gave).
bool holdsType(const sg::Object* object, DataType type);

// Every stage plugin the registry knows, sorted by name.
std::vector<sg::ref_ptr<Stage>> loadAllStages(sg::Registry& registry);

// Before anything runs: each stage's input must be the previous stage's output (or, for the
// first, `initial`, the type of the data the caller supplies; nullopt for none).
std::optional<sg::Diagnostic> checkChain(const std::vector<sg::ref_ptr<Stage>>& stages,
                                         std::optional<DataType> initial);

// Told what the runner is doing, for a progress display.
class RunObserver : public ProgressSink {
 public:
  virtual void stageStarted(std::size_t index, std::size_t count, const std::string& name) = 0;
  virtual void stageFinished(std::size_t index, const std::string& name, double ms, bool ok) = 0;
  void progress(double) override {}
};

struct StageRecord {
  std::string name;
  double ms = 0;
  std::vector<std::pair<std::string, double>> counts;
  ParameterValues parameters;  // resolved, defaults included
  std::string role;            // which of several steps of one stage (StageGraph), or empty
};

struct RunOutcome {
  std::vector<sg::ref_ptr<sg::Object>> outputs;  // one per stage that ran
  std::vector<StageRecord> stages;
  std::vector<sg::Diagnostic> warnings;
  std::optional<sg::Diagnostic> error;  // names the stage that failed
  bool cancelled = false;  // the observer's cancelled() stopped the run (error says so)
  double totalMs = 0;
  bool ok() const { return !error; }
};

// The error of a run that the observer cancelled: "the run was cancelled" and where.
sg::Diagnostic cancelledError(const std::string& where);

// Checks the chain, then runs the stages in order, each on the previous output (the first on
// `initial`, which may be null). Stops at the first error, or when the observer's cancelled()
// is true before a stage or after one failed (the outcome then says cancelled).
RunOutcome runChain(const std::vector<sg::ref_ptr<Stage>>& stages,
                    const std::vector<ParameterValues>& parameters, sg::ref_ptr<sg::Object> initial,
                    RunObserver& observer);

// FNV-1a over the relative names and sizes of the input files (folders recursively, in sorted
// order): identifies the input in a report without a byte of patient data.
std::string hashInputs(const std::vector<std::filesystem::path>& inputs);

// The JSON run report: total_ms, stages [{name, ms, counts, parameters}], input_hash, versions
// (component -> version text, supplied by the caller that knows them).
std::string reportJson(const RunOutcome& outcome, const std::string& inputHash,
                       const std::vector<std::pair<std::string, std::string>>& versions);
// Written through a temporary sibling, renamed on success.
std::optional<sg::Diagnostic> writeTextFile(const std::filesystem::path& file,
                                            const std::string& text);

}  // namespace hes::pipeline
