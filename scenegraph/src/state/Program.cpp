#include "sg/state/Program.h"

namespace sg {

const char* toString(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::Vertex:
      return "vertex";
    case ShaderStage::Fragment:
      return "fragment";
    case ShaderStage::Geometry:
      return "geometry";
    case ShaderStage::TessControl:
      return "tess_control";
    case ShaderStage::TessEvaluation:
      return "tess_evaluation";
    case ShaderStage::Compute:
      return "compute";
  }
  return "unknown";
}

}  // namespace sg
