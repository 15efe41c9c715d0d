#include "pipeline/stage/StageGraph.h"

#include <chrono>

namespace hes::pipeline {

namespace {

std::string describe(const std::vector<GraphStep>& steps, std::size_t n) {
  std::string text = "step " + std::to_string(n + 1) + " '" + steps[n].stage->name();
  if (!steps[n].role.empty()) text += " (" + steps[n].role + ")";
  return text + "'";
}

}  // namespace

std::optional<sg::Diagnostic> checkGraph(const std::vector<GraphStep>& steps) {
  if (steps.empty()) return sg::Diagnostic::inFile("pipeline", "the pipeline has no stages");
  for (std::size_t n = 0; n < steps.size(); ++n) {
    if (!steps[n].stage) return sg::Diagnostic::inFile("pipeline", "a step has no stage");
    const auto wanted = steps[n].stage->inputs();
    if (wanted.size() != steps[n].inputs.size()) {
      return sg::Diagnostic::inFile(
          "pipeline", describe(steps, n) + " takes " + std::to_string(wanted.size()) +
                          " inputs but is given " + std::to_string(steps[n].inputs.size()));
    }
    for (std::size_t k = 0; k < wanted.size(); ++k) {
      const std::size_t from = steps[n].inputs[k];
      if (from >= n) {
        return sg::Diagnostic::inFile("pipeline",
                                      describe(steps, n) + " reads a step that comes after it");
      }
      const DataType given = steps[from].stage->output();
      if (given != wanted[k]) {
        return sg::Diagnostic::inFile(
            "pipeline", describe(steps, n) + " needs a " + toString(wanted[k]) + " as input " +
                            std::to_string(k + 1) + " but " + describe(steps, from) + " gives a " +
                            toString(given));
      }
    }
    auto resolved = steps[n].stage->resolve(steps[n].parameters);
    if (auto* error = std::get_if<sg::Diagnostic>(&resolved)) return *error;
  }
  return std::nullopt;
}

RunOutcome runGraph(const std::vector<GraphStep>& steps, RunObserver& observer, bool keepOutputs) {
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  RunOutcome outcome;
  const auto start = Clock::now();
  if (auto error = checkGraph(steps)) {
    outcome.error = error;
    return outcome;
  }
  std::vector<std::size_t> lastUse(steps.size(), 0);
  for (std::size_t n = 0; n < steps.size(); ++n) {
    for (std::size_t from : steps[n].inputs)
      lastUse[from] = n;
  }
  for (std::size_t n = 0; n < steps.size(); ++n) {
    Stage& stage = *steps[n].stage;
    if (observer.cancelled()) {
      outcome.error = cancelledError("before " + describe(steps, n));
      outcome.cancelled = true;
      break;
    }
    const ParameterValues resolved = std::get<ParameterValues>(stage.resolve(steps[n].parameters));
    observer.stageStarted(n, steps.size(), stage.name());
    const auto t0 = Clock::now();
    StageInputs inputs;
    for (std::size_t from : steps[n].inputs)
      inputs.push_back(outcome.outputs[from]);
    StageResult result;
    try {
      result = stage.run(inputs, resolved, observer);
    } catch (const std::exception& e) {
      result.error = sg::Diagnostic::inFile(stage.name(), std::string("failed: ") + e.what());
    }
    inputs.clear();
    const double took = ms(t0, Clock::now());
    if (!result.error && (!result.output || !holdsType(result.output.get(), stage.output()))) {
      result.error = sg::Diagnostic::inFile(
          stage.name(), "the stage gave no " + std::string(toString(stage.output())));
    }
    observer.stageFinished(n, stage.name(), took, !result.error);
    outcome.warnings.insert(outcome.warnings.end(), result.warnings.begin(), result.warnings.end());
    outcome.stages.push_back({stage.name(), took, result.counts, resolved, steps[n].role});
    if (result.error) {
      outcome.cancelled = observer.cancelled();
      outcome.error = outcome.cancelled ? cancelledError(describe(steps, n)) : result.error;
      break;
    }
    outcome.outputs.push_back(result.output);
    if (!keepOutputs) {
      for (std::size_t from : steps[n].inputs) {
        if (lastUse[from] == n && !steps[from].keepOutput) outcome.outputs[from] = nullptr;
      }
    }
  }
  outcome.totalMs = ms(start, Clock::now());
  return outcome;
}

}  // namespace hes::pipeline
