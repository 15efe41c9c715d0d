// hes-pipeline liver: the paper's whole pipeline in one command, from a DICOM series (or a
// MetaImage volume) and three seeds to a textured, lit, touchable liver scene. The work is
// hes_liver's runLiverJob (pipeline/liver), which the viewer runs too; this prints.
#include <cstdio>

#include "PipelineCommands.h"
#include "TerminalProgress.h"
#include "liver/LiverJob.h"
#include "sg/io/Registry.h"

namespace hes::pipeline {
namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "hes-pipeline: %s\n", message.c_str());
  return 1;
}

}  // namespace

int liver(LiverArguments a) {
  auto made = liver::liverJobFromRequest(a.input, a.out);
  if (auto* bad = std::get_if<std::string>(&made)) return fail(*bad);
  liver::LiverJobInput input = std::get<liver::LiverJobInput>(made);
  if (a.noTruth) input.truth.clear();  // the user's and the case's
  if (a.havePreset) input.preset = a.preset;
  input.keep = a.keep;

  sg::Registry registry;
  TerminalProgress progress(a.input.quiet);
  const liver::LiverJobResult result = liver::runLiverJob(input, registry, progress);
  if (!a.input.quiet) {
    for (const auto& warning : result.warnings)
      std::fprintf(stderr, "hes-pipeline: warning: %s\n", warning.format().c_str());
  }
  if (result.error) return fail(result.error->format());
  std::printf(
      "Wrote %s: liver.osgt, liver.ply, the textures, liver_mask.mha, case.json and "
      "report.json; %.0f triangles, %.1f ml, in %.0f ms\n",
      a.out.c_str(), result.triangles, result.volumeMl, result.totalMs);
  if (result.report.contains("truth")) {
    const auto& t = result.report["truth"];
    std::printf(
        "Against %s: mean distance %.2f mm (95%% within %.2f mm), volume %.1f ml (%+.1f%%)\n",
        input.truth.c_str(), double(t["mean_distance_mm"]), double(t["p95_distance_mm"]),
        double(t["volume_ml"]), double(t["volume_change_percent"]));
  }
  return 0;
}

}  // namespace hes::pipeline
