#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sg {

enum class ShaderStage : std::uint8_t {
  Vertex,
  Fragment,
  Geometry,
  TessControl,
  TessEvaluation,
  Compute
};

// A shader given either by name (loaded by the renderer from the shaders folder) or by source.
struct Shader {
  ShaderStage stage = ShaderStage::Vertex;
  std::string name;
  std::string source;
};

struct Program {
  std::string name;
  std::vector<Shader> shaders;
  bool empty() const { return shaders.empty(); }
};

const char* toString(ShaderStage stage);

}  // namespace sg
