#pragma once

#include <map>
#include <string>
#include <vector>

#include "sg/core/Inherit.h"
#include "sg/core/Object.h"
#include "sg/state/Program.h"
#include "sg/state/Texture.h"
#include "sg/state/Uniform.h"

namespace sg {

// What a subtree is drawn with: a program, textures per unit and typed uniforms. No GL enums:
// the renderer maps these onto GL state.
class StateSet : public Inherit<Object, StateSet> {
 public:
  Program program;
  std::map<unsigned, Texture> textures;
  std::vector<Uniform> uniforms;

  // Sets a uniform, replacing one of the same name.
  void setUniform(const std::string& name, UniformValue value);
  const Uniform* findUniform(const std::string& name) const;

  bool empty() const { return program.empty() && textures.empty() && uniforms.empty(); }
};

}  // namespace sg
