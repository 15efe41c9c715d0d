#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sg/core/Inherit.h"
#include "sg/core/Object.h"
#include "sg/state/Program.h"
#include "sg/state/Texture.h"
#include "sg/state/Uniform.h"

namespace sg {

// Which faces are not drawn, as GL_CULL_FACE with osg::CullFace's mode. A front face winds
// counter-clockwise on the screen (OpenGL's default), so Back leaves the outside of a closed,
// outward surface, and the rasteriser does not shade the half of it that faces away.
enum class FaceCulling { Off, Back, Front, FrontAndBack };

// What a subtree is drawn with: a program, textures per unit, typed uniforms and face culling.
// No GL enums: the renderer maps these onto GL state.
class StateSet : public Inherit<Object, StateSet> {
 public:
  Program program;
  std::map<unsigned, Texture> textures;
  std::vector<Uniform> uniforms;
  // Unset: as the parent's (Off at the root, as OpenGL starts).
  std::optional<FaceCulling> faceCulling;

  // Sets a uniform, replacing one of the same name.
  void setUniform(const std::string& name, UniformValue value);
  const Uniform* findUniform(const std::string& name) const;

  bool empty() const {
    return program.empty() && textures.empty() && uniforms.empty() && !faceCulling;
  }
};

}  // namespace sg
