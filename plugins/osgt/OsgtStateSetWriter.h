#pragma once

#include "OsgtWriteState.h"
#include "sg/state/StateSet.h"

namespace hes::osgt {

// Writes a node's `StateSet TRUE { osg::StateSet { ... } }`: the program as an osg::Program in
// the AttributeList, textures as osg::Texture2D per unit (with GL_TEXTURE_2D switched on, as
// OpenSceneGraph does), uniforms as osg::Uniform. A state set used twice is written once.
class OsgtStateSetWriter {
 public:
  explicit OsgtStateSetWriter(OsgtWriteState& state) : state_(state), out_(state.out) {}

  void write(const sg::StateSet& stateSet);

 private:
  void writeProgram(const sg::Program& program);
  void writeCullFace(sg::FaceCulling faces);
  void writeTextures(const sg::StateSet& stateSet);
  void writeTexture(const sg::Texture& texture);
  void writeImage(const sg::Image& image);
  void writeUniform(const sg::Uniform& uniform);

  OsgtWriteState& state_;
  OsgtTextWriter& out_;
};

}  // namespace hes::osgt
