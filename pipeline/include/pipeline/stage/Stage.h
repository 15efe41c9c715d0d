#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "sg/core/Inherit.h"
#include "sg/core/Object.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

// What flows between stages. Data travels as sg::ref_ptr<sg::Object> so that a stage plugin
// needs no knowledge of the others; the runner checks the declared types before a run starts and
// each stage checks the object it is given.
// TextureSet: pipeline/texture/TextureSet.h; Scene: an sg::Node, the root of a scene graph.
enum class DataType { ImageVolume, LabelVolume, SurfaceMesh, TextureSet, Scene };
const char* toString(DataType type);

enum class ParameterType { Int, Double, String, Bool, IVec3List, DVec3List };
const char* toString(ParameterType type);

struct ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::Double;
  std::string defaultText;
  std::string help;
  bool required = false;  // a run without it is refused before any stage starts
};

// Parameter values as text, as they come from a command line or a preset; each stage parses
// them against its specs, so a preset and the CLI share one spelling.
using ParameterValues = std::map<std::string, std::string>;

using StageInputs = std::vector<sg::ref_ptr<sg::Object>>;

// Receives the fraction (0..1) of the running stage that is done, and may ask the run to stop.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void progress(double fraction) = 0;
  // True once whoever watches the run wants it stopped (a viewer's Cancel). The runner asks
  // between stages; a long stage asks in its loops and returns an error. May be called from the
  // thread that runs the stages, so an override reads an atomic.
  virtual bool cancelled() const { return false; }
};

struct StageResult {
  sg::ref_ptr<sg::Object> output;  // null on error
  std::optional<sg::Diagnostic> error;
  std::vector<sg::Diagnostic> warnings;
  // Figures for the run report (voxels, triangles, iterations), in the order they were added.
  std::vector<std::pair<std::string, double>> counts;
  bool ok() const { return !error && output; }
};

// A pipeline step, made by a stage plugin. run() must never throw: plugins sit behind a C
// boundary and the runner reports errors as values.
class Stage : public sg::Inherit<sg::Object, Stage> {
 public:
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  virtual std::vector<DataType> inputs() const = 0;
  virtual DataType output() const = 0;
  virtual std::vector<ParameterSpec> parameters() const = 0;
  virtual StageResult run(const StageInputs& inputs, const ParameterValues& values,
                          ProgressSink& progress) = 0;

  // The values with defaults filled in; an unknown or missing required name is an error naming
  // this stage, so a typo in a preset is not silently ignored.
  std::variant<ParameterValues, sg::Diagnostic> resolve(const ParameterValues& values) const;
};

}  // namespace hes::pipeline
