#pragma once

#include <memory>
#include <optional>

#include "OsgtReadContext.h"
#include "sg/state/StateSet.h"

namespace hes::osgt {

// Reads osg::StateSet and what it holds that HES has a place for: an osg::Program with its
// shaders, osg::Texture2D per unit with its image's file name, uniforms, and face culling (the
// GL_CULL_FACE mode with osg::CullFace). Other attributes
// (osg::Material, osg::BlendFunc, ...) are skipped with a warning.
class OsgtStateSetReader {
 public:
  explicit OsgtStateSetReader(OsgtReadContext& context) : context_(context) {}

  // `osg::StateSet { ... }`; null if it was skipped.
  sg::ref_ptr<sg::StateSet> readStateSetObject();
  // `osg::Viewport { ... Area x y w h }`, which osg::Camera shares with its state set.
  std::shared_ptr<const glm::ivec4> readViewportObject(const OsgtObjectHeader& header);

 private:
  // GL_CULL_FACE and osg::CullFace as found; they make StateSet::faceCulling together.
  struct Culling {
    std::optional<bool> enabled;
    std::optional<sg::FaceCulling> faces;
  };
  void readModeList(Culling& culling);
  void readAttributeList(sg::StateSet& stateSet, Culling& culling);
  std::shared_ptr<const sg::FaceCulling> readCullFace(const OsgtObjectHeader& header);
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
