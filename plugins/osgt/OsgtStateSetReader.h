#pragma once

#include <memory>

#include "OsgtReadContext.h"
#include "sg/state/StateSet.h"

namespace hes::osgt {

// Reads osg::StateSet and what it holds that HES has a place for: an osg::Program with its
// shaders, osg::Texture2D per unit with its image's file name, and uniforms. Other attributes
// (osg::Material, osg::BlendFunc, ...) are skipped with a warning.
class OsgtStateSetReader {
 public:
  explicit OsgtStateSetReader(OsgtReadContext& context) : context_(context) {}

  // `osg::StateSet { ... }`; null if it was skipped.
  sg::ref_ptr<sg::StateSet> readStateSetObject();
  // `osg::Viewport { ... Area x y w h }`, which osg::Camera shares with its state set.
  std::shared_ptr<const glm::ivec4> readViewportObject(const OsgtObjectHeader& header);

 private:
  void readAttributeList(sg::StateSet& stateSet);
  void readTextureAttributeList(sg::StateSet& stateSet);
  void readUniformList(sg::StateSet& stateSet);
  void skipAttributeValue();
  std::shared_ptr<const sg::Program> readProgram(const OsgtObjectHeader& header);
  std::shared_ptr<const sg::Shader> readShader();
  std::shared_ptr<const sg::Texture> readTexture2D(const OsgtObjectHeader& header);
  sg::ref_ptr<sg::Image> readImage(const OsgtToken& field);
  void loadPixels(const sg::ref_ptr<sg::Image>& image, const OsgtToken& at);
  std::shared_ptr<const sg::Uniform> readUniform();
  std::shared_ptr<const std::vector<double>> readUniformElements();

  OsgtReadContext& context_;
};

}  // namespace hes::osgt
