// The `dilate` stage: every voxel within radius_mm of the mask joins it.
#include <cmath>
#include <exception>
#include <vector>

#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Stage.h"
#include "pipeline/volume/Volume.h"
#include "sg/io/Plugin.h"

namespace hesexample {

using namespace hes::pipeline;

namespace {

// Big enough for any clinical use; the ball's voxel count grows with its cube.
constexpr double kMaxRadiusMm = 50.0;
constexpr double kMaxBall = 1e6;  // voxels in the box around the ball

class DilateStage : public Stage {
 public:
  // The name presets and `hes-pipeline stages` use; it matches the descriptor's `handles`.
  std::string name() const override { return "dilate"; }
  std::string description() const override {
    return "example plugin: grows a mask by a ball of radius_mm (mm, the scan's spacing)";
  }
  // The runner checks these against the neighbours in a chain before anything runs.
  std::vector<DataType> inputs() const override { return {DataType::LabelVolume}; }
  DataType output() const override { return DataType::LabelVolume; }
  std::vector<ParameterSpec> parameters() const override {
    return {{"radius_mm", ParameterType::Double, "2", "radius of the ball, mm (0 to 50)"}};
  }

  // `values` has every parameter: the runner filled in the defaults (Stage::resolve) and refused
  // unknown names before the first stage ran. Errors are values; nothing may be thrown.
  StageResult run(const StageInputs& inputs, const ParameterValues& values,
                  ProgressSink& progress) override {
    StageResult result;
    try {
      const auto* mask =
          inputs.size() == 1 ? dynamic_cast<const LabelVolume*>(inputs[0].get()) : nullptr;
      if (!mask) {
        result.error = sg::Diagnostic::inFile("dilate", "needs one LabelVolume as input");
        return result;
      }
      const auto radius = parseDouble(values.at("radius_mm"));
      if (!radius || *radius < 0.0 || *radius > kMaxRadiusMm) {
        result.error =
            sg::Diagnostic::inFile("dilate", "radius_mm must be a number from 0 to 50, not '" +
                                                 values.at("radius_mm") + "'");
        return result;
      }
      // The input may be shared with other stages (or saved after this one): never change it.
      auto grown = LabelVolume::create(mask->geometry, std::uint8_t(0));
      grown->modality = mask->modality;
      const VolumeGeometry& g = mask->geometry;
      // A fine spacing makes a big ball: refuse before allocating it.
      const glm::dvec3 reach = glm::floor(glm::dvec3(*radius) / g.spacing);
      const double boxVoxels = (2 * reach.x + 1) * (2 * reach.y + 1) * (2 * reach.z + 1);
      if (!(g.spacing.x > 0 && g.spacing.y > 0 && g.spacing.z > 0) || !(boxVoxels <= kMaxBall)) {
        result.error = sg::Diagnostic::inFile(
            "dilate", "radius_mm " + values.at("radius_mm") + " spans too many voxels");
        return result;
      }
      const std::vector<glm::ivec3> ball = ballOffsets(*radius, g.spacing);
      std::size_t before = 0;
      for (int k = 0; k < g.dims.z; ++k) {
        for (int j = 0; j < g.dims.y; ++j) {
          for (int i = 0; i < g.dims.x; ++i) {
            if (!mask->at(i, j, k)) continue;
            ++before;
            for (const glm::ivec3& d : ball) {
              const glm::ivec3 p(i + d.x, j + d.y, k + d.z);
              if (g.contains(p)) grown->at(p.x, p.y, p.z) = 1;
            }
          }
        }
        progress.progress(double(k + 1) / g.dims.z);
        // A viewer's Cancel: a long stage asks between slices and stops with an error.
        if (progress.cancelled()) {
          result.error = sg::Diagnostic::inFile("dilate", "cancelled");
          return result;
        }
      }
      std::size_t after = 0;
      for (std::uint8_t v : grown->voxels)
        after += v != 0;
      // Counts go into the run report (hes-pipeline run --report), in this order.
      result.counts = {{"voxels_before", double(before)},
                       {"voxels", double(after)},
                       {"ball_voxels", double(ball.size())}};
      if (before == 0)
        result.warnings.push_back(sg::Diagnostic::inFile("dilate", "the input mask is empty"));
      result.output = grown;
    } catch (const std::exception& e) {
      result.error = sg::Diagnostic::inFile("dilate", e.what());
    }
    return result;
  }

 private:
  // The voxel offsets within `radiusMm` of the centre, for a grid of `spacing` mm.
  static std::vector<glm::ivec3> ballOffsets(double radiusMm, const glm::dvec3& spacing) {
    const glm::ivec3 reach(glm::floor(glm::dvec3(radiusMm) / spacing));
    std::vector<glm::ivec3> ball;
    for (int z = -reach.z; z <= reach.z; ++z) {
      for (int y = -reach.y; y <= reach.y; ++y) {
        for (int x = -reach.x; x <= reach.x; ++x) {
          const glm::dvec3 mm = glm::dvec3(x, y, z) * spacing;
          if (glm::dot(mm, mm) <= radiusMm * radiusMm) ball.emplace_back(x, y, z);
        }
      }
    }
    return ball;
  }
};

}  // namespace
}  // namespace hesexample

// Kind, plugin name, the stage name it handles, a description, the class.
HES_PLUGIN(HES_PLUGIN_STAGE, "dilate", "dilate", "example stage: grows a mask by a ball",
           hesexample::DilateStage)
