#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/stage/Runner.h"

namespace hes::pipeline {

// One step of a pipeline whose stages take several inputs or share one (the liver pipeline:
// one smoothed mesh decimated twice, the uv stage taking both results).
struct GraphStep {
  sg::ref_ptr<Stage> stage;
  ParameterValues parameters;
  std::vector<std::size_t> inputs;  // indices of earlier steps, one per stage input, in order
  std::string role;                 // tells two steps of one stage apart in the report ("hpm")
  bool keepOutput = false;          // stays in the outcome after its last reader (a saved mask)
};

// Before anything runs: every input names an earlier step whose output type is what the stage
// takes there, and every step's parameters resolve.
std::optional<sg::Diagnostic> checkGraph(const std::vector<GraphStep>& steps);

// Checks, then runs the steps in order. An output no later step needs is let go as soon as the
// last one has read it (a CT volume is hundreds of megabytes), unless `keepOutputs` or the
// step's keepOutput. The outcome's outputs hold one entry per step that ran (null when let go).
// The observer's cancelled() stops the run as in runChain.
RunOutcome runGraph(const std::vector<GraphStep>& steps, RunObserver& observer,
                    bool keepOutputs = false);

}  // namespace hes::pipeline
