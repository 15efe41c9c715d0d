// The levelset stage: the threshold level set from three seeds and an intensity window.
#include "ThresholdLevelSet.h"
#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Stage.h"
#include "sg/io/Plugin.h"

namespace hes::pipeline {
namespace {

class LevelSetStage : public Stage {
 public:
  std::string name() const override { return "levelset"; }
  std::string description() const override {
    return "threshold level set from seeds inside [lower, upper]; the seeds' component, holes "
           "filled";
  }
  std::vector<DataType> inputs() const override { return {DataType::ImageVolume}; }
  DataType output() const override { return DataType::LabelVolume; }
  std::vector<ParameterSpec> parameters() const override {
    // Defaults are the library's, written out so that `stages` and the report show them.
    const LevelSetParameters d;
    return {
        {"lower", ParameterType::Double, "", "lowest intensity inside the organ", true},
        {"upper", ParameterType::Double, "", "highest intensity inside the organ", true},
        {"seeds", ParameterType::IVec3List, "", "seed voxels i,j,k;i,j,k;... (or seeds_mm)"},
        {"seeds_mm", ParameterType::DVec3List, "",
         "seed points in patient mm x,y,z;...; each goes to its nearest voxel"},
        {"smoothing_sigma_mm", ParameterType::Double, text(d.smoothingSigmaMm),
         "Gaussian pre-smoothing of the image, mm"},
        {"ramp_fraction", ParameterType::Double, text(d.rampFraction),
         "fraction of the window over which the speed ramps from -1 to 1"},
        {"opening_radius_mm", ParameterType::Double, text(d.openingRadiusMm),
         "opening of the initial front: cuts bridges to neighbours thinner than twice this"},
        {"initial_radius_mm", ParameterType::Double, text(d.initialRadiusMm),
         "spheres around the seeds always inside the initial front"},
        {"neck_ratio", ParameterType::Double, text(d.neckRatio),
         "split the opening's core where parts meet at a depth below this fraction of the "
         "shallower part's deepest point (0: off)"},
        {"refine_window", ParameterType::String, "auto",
         "auto|on|off: raise lower to the organ's median - lower_spreads robust spreads (auto: "
         "MR yes, CT no)"},
        {"lower_spreads", ParameterType::Double, text(d.lowerSpreads),
         "robust spreads below the organ's median that the refined lower threshold lies"},
        {"propagation_weight", ParameterType::Double, text(d.propagationWeight),
         "weight of the threshold speed"},
        {"curvature_weight", ParameterType::Double, text(d.curvatureWeight),
         "weight of the mean-curvature term, mm"},
        {"max_iterations", ParameterType::Int, std::to_string(d.maxIterations),
         "most level-set iterations"},
        {"max_rms_change", ParameterType::Double, text(d.maxRmsChange),
         "stop when the RMS change per iteration falls below this, mm"},
        {"fill_holes", ParameterType::Bool, d.fillHoles ? "true" : "false",
         "fill holes in 3D and in each axial slice"},
        {"threads", ParameterType::Int, std::to_string(d.threads), "worker threads"},
    };
  }
  StageResult run(const StageInputs& inputs, const ParameterValues& values,
                  ProgressSink& progress) override {
    StageResult result;
    try {
      const auto* image =
          inputs.size() == 1 ? dynamic_cast<const ImageVolume*>(inputs[0].get()) : nullptr;
      if (!image) {
        result.error = sg::Diagnostic::inFile("levelset", "needs one ImageVolume as input");
        return result;
      }
      LevelSetParameters p;
      std::string bad;
      const auto number = [&](const char* key, double& out) {
        if (auto v = parseDouble(values.at(key)))
          out = *v;
        else
          bad = key;
      };
      const auto integer = [&](const char* key, int& out) {
        if (auto v = parseInt(values.at(key)))
          out = *v;
        else
          bad = key;
      };
      number("lower", p.lower);
      number("upper", p.upper);
      number("smoothing_sigma_mm", p.smoothingSigmaMm);
      number("ramp_fraction", p.rampFraction);
      number("opening_radius_mm", p.openingRadiusMm);
      number("initial_radius_mm", p.initialRadiusMm);
      number("neck_ratio", p.neckRatio);
      number("propagation_weight", p.propagationWeight);
      number("curvature_weight", p.curvatureWeight);
      number("lower_spreads", p.lowerSpreads);
      if (const std::string& r = values.at("refine_window"); r == "auto")
        p.refineWindow = WindowRefinement::Auto;
      else if (r == "on" || r == "true")
        p.refineWindow = WindowRefinement::On;
      else if (r == "off" || r == "false")
        p.refineWindow = WindowRefinement::Off;
      else
        bad = "refine_window";
      number("max_rms_change", p.maxRmsChange);
      integer("max_iterations", p.maxIterations);
      integer("threads", p.threads);
      if (auto v = parseBool(values.at("fill_holes")))
        p.fillHoles = *v;
      else
        bad = "fill_holes";
      if (auto v = parseIVec3List(values.at("seeds")))
        p.seeds = *v;
      else
        bad = "seeds";
      if (auto v = parseDVec3List(values.at("seeds_mm"))) {
        // Nearest voxel: the same point a viewer shows under the cursor.
        for (const auto& mm : *v) {
          p.seeds.push_back(glm::ivec3(glm::round(image->geometry.physicalToIndex(mm))));
        }
      } else {
        bad = "seeds_mm";
      }
      if (!bad.empty()) {
        result.error = sg::Diagnostic::inFile(
            "levelset", "parameter '" + bad + "' has a bad value '" + values.at(bad) + "'");
        return result;
      }
      progress.progress(0.0);
      p.progress = [&progress](double f) { progress.progress(f); };
      p.cancelled = [&progress] { return progress.cancelled(); };
      LevelSetReport report;
      auto segmented = segmentThresholdLevelSet(*image, p, &report);
      for (const auto& warning : report.warnings) {
        result.warnings.push_back(sg::Diagnostic::inFile("levelset", warning));
      }
      if (auto* error = std::get_if<sg::Diagnostic>(&segmented)) {
        result.error = *error;
        return result;
      }
      result.output = std::get<sg::ref_ptr<LabelVolume>>(segmented);
      result.counts = {
          {"iterations", report.iterations},      {"initial_voxels", double(report.initialVoxels)},
          {"voxels", double(report.finalVoxels)}, {"organ_median", report.organMedian},
          {"organ_spread", report.organSpread},   {"refined_lower", report.refinedLower},
          {"smoothing_ms", report.smoothingMs},   {"initial_front_ms", report.initialFrontMs},
          {"evolution_ms", report.evolutionMs},   {"finish_ms", report.finishMs}};
      progress.progress(1.0);
    } catch (const std::exception& e) {
      result.error = sg::Diagnostic::inFile("levelset", e.what());
    }
    return result;
  }

 private:
  static std::string text(double value) {
    std::string s = std::to_string(value);
    // to_string gives six decimals; trailing zeros only clutter the listing.
    while (s.size() > 1 && s.back() == '0')
      s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
  }
};

}  // namespace
}  // namespace hes::pipeline

HES_PLUGIN(HES_PLUGIN_STAGE, "levelset", "levelset", "threshold level set segmentation from seeds",
           hes::pipeline::LevelSetStage)
