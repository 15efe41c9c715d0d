// The smooth stage: Laplacian or Taubin smoothing of a surface mesh with Delaunay edge flips.
#include "MeshSmoothing.h"
#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Stage.h"
#include "sg/io/Plugin.h"

namespace hes::pipeline {
namespace {

sg::Diagnostic badParameter(const std::string& name, const std::string& value,
                            const std::string& expected) {
  return sg::Diagnostic::inFile(
      "smooth", "parameter '" + name + "' is '" + value + "', expected " + expected);
}

// The options from the resolved parameter values, or what is wrong with them.
std::variant<SmoothingOptions, sg::Diagnostic> parseOptions(const ParameterValues& values) {
  SmoothingOptions o;
  const auto& roundsText = values.at("rounds");
  const auto rounds = parseInt(roundsText);
  if (!rounds) return badParameter("rounds", roundsText, "a whole number");
  o.rounds = *rounds;
  const auto& relaxationText = values.at("relaxation");
  const auto relaxation = parseDouble(relaxationText);
  if (!relaxation) return badParameter("relaxation", relaxationText, "a number in (0, 1]");
  o.relaxation = *relaxation;
  const auto& weights = values.at("weights");
  if (weights == "uniform") {
    o.weights = smooth::LaplacianWeights::Uniform;
  } else if (weights == "cotangent") {
    o.weights = smooth::LaplacianWeights::Cotangent;
  } else {
    return badParameter("weights", weights, "'uniform' or 'cotangent'");
  }
  const auto& method = values.at("method");
  if (method == "laplacian") {
    o.method = SmoothingMethod::Laplacian;
  } else if (method == "taubin") {
    o.method = SmoothingMethod::Taubin;
  } else {
    return badParameter("method", method, "'laplacian' or 'taubin'");
  }
  const auto& muText = values.at("taubin_mu");
  const auto mu = parseDouble(muText);
  if (!mu) return badParameter("taubin_mu", muText, "a negative number");
  o.taubinMu = *mu;
  const auto& flipsText = values.at("delaunay_flips");
  const auto flips = parseBool(flipsText);
  if (!flips) return badParameter("delaunay_flips", flipsText, "true or false");
  o.delaunayFlips = *flips;
  if (auto error = MeshSmoothing::validate(o)) return *error;
  return o;
}

// The parameter defaults below are text; these keep them equal to the library's.
constexpr SmoothingOptions kDefaults;
static_assert(kDefaults.rounds == 25 && kDefaults.relaxation == 0.5 &&
              kDefaults.taubinMu == -0.53 && kDefaults.delaunayFlips &&
              kDefaults.weights == smooth::LaplacianWeights::Uniform &&
              kDefaults.method == SmoothingMethod::Laplacian);

class SmoothStage : public Stage {
 public:
  std::string name() const override { return "smooth"; }
  std::string description() const override {
    return "Laplacian smoothing (the paper's equation 1) or Taubin's volume-keeping lambda|mu, "
           "with Delaunay edge flips after every round";
  }
  std::vector<DataType> inputs() const override { return {DataType::SurfaceMesh}; }
  DataType output() const override { return DataType::SurfaceMesh; }
  std::vector<ParameterSpec> parameters() const override {
    return {
        {"rounds", ParameterType::Int, "25",
         "smoothing rounds, each followed by Delaunay flips (the paper: 25); 0 copies the mesh"},
        {"relaxation", ParameterType::Double, "0.5",
         "step towards the weighted centroid of the ring per round, in (0, 1] (lambda for taubin)"},
        {"weights", ParameterType::String, "uniform",
         "neighbour weights: uniform (w = 1; also evens out the triangles) or cotangent "
         "(w = cot alpha + cot beta, clamped >= 0; follows the shape, leaves slivers as they are)"},
        {"method", ParameterType::String, "laplacian",
         "laplacian (the paper's; shrinks the organ) or taubin (a lambda then a mu step per round; "
         "keeps the volume)"},
        {"taubin_mu", ParameterType::Double, "-0.53",
         "Taubin's second, inflating step, in [-1, -relaxation); used by method=taubin only"},
        {"delaunay_flips", ParameterType::Bool, "true",
         "flip edges whose opposite angles sum to more than pi after every round"}};
  }
  StageResult run(const StageInputs& inputs, const ParameterValues& values,
                  ProgressSink& progress) override {
    StageResult result;
    try {
      const auto* input =
          inputs.size() == 1 ? dynamic_cast<const SurfaceMesh*>(inputs[0].get()) : nullptr;
      if (!input) {
        result.error = sg::Diagnostic::inFile("smooth", "needs one SurfaceMesh as input");
        return result;
      }
      auto parsed = parseOptions(values);
      if (auto* error = std::get_if<sg::Diagnostic>(&parsed)) {
        result.error = *error;
        return result;
      }
      const auto& options = std::get<SmoothingOptions>(parsed);
      // Taubin's filter (1 - lambda k)(1 - mu k) must stay within [-1, 1] up to k = 2, the top of
      // the normalised Laplacian's spectrum, or the roughest ripples grow round after round.
      if (options.method == SmoothingMethod::Taubin &&
          (1.0 - 2.0 * options.relaxation) * (1.0 - 2.0 * options.taubinMu) < -1.0) {
        result.warnings.push_back(sg::Diagnostic::inFile(
            "smooth",
            "taubin with relaxation above 0.5 and this mu may amplify the finest "
            "ripples; relaxation 0.5 with mu -0.53 is stable"));
      }
      progress.progress(0.0);
      // The runner keeps every stage's output, so the input is copied, not changed.
      auto output = SurfaceMesh::create();
      output->mesh = input->mesh;
      auto smoothed = MeshSmoothing(std::get<SmoothingOptions>(parsed))
                          .run(
                              output->mesh, [&](double f) { progress.progress(f); },
                              [&] { return progress.cancelled(); });
      if (auto* error = std::get_if<sg::Diagnostic>(&smoothed)) {
        result.error = *error;
        return result;
      }
      const auto& r = std::get<SmoothingReport>(smoothed);
      result.counts = {{"rounds", double(r.rounds)},
                       {"flips", double(r.flips)},
                       {"volume_before_ml", r.volumeBeforeMl()},
                       {"volume_after_ml", r.volumeAfterMl()},
                       {"volume_change_percent", r.volumeChangePercent()},
                       {"min_angle_before_deg", r.before.minAngleDeg},
                       {"min_angle_after_deg", r.after.minAngleDeg},
                       {"mean_min_angle_before_deg", r.before.meanMinAngleDeg},
                       {"mean_min_angle_after_deg", r.after.meanMinAngleDeg},
                       {"vertices", double(output->mesh.n_vertices())},
                       {"triangles", double(output->mesh.n_faces())}};
      result.output = output;
      progress.progress(1.0);
    } catch (const std::exception& e) {
      result.error = sg::Diagnostic::inFile("smooth", e.what());
    }
    return result;
  }
};

}  // namespace
}  // namespace hes::pipeline

HES_PLUGIN(HES_PLUGIN_STAGE, "smooth", "smooth", "Laplacian or Taubin mesh smoothing",
           hes::pipeline::SmoothStage)
