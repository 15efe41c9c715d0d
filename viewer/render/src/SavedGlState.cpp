#include "SavedGlState.h"

namespace hes::render {
namespace {

void setEnabled(GLenum capability, GLboolean on) {
  if (on)
    glEnable(capability);
  else
    glDisable(capability);
}

}  // namespace

SavedGlState::SavedGlState() {
  glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray_);
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer_);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
  glActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture0_);
  glGetIntegerv(GL_SAMPLER_BINDING, &sampler0_);
  glGetIntegerv(GL_VIEWPORT, viewport_.data());
  // A core context has one mode for both faces; drivers still write two values.
  glGetIntegerv(GL_POLYGON_MODE, polygonMode_.data());
  glGetBooleanv(GL_COLOR_WRITEMASK, colorMask_.data());
  glGetIntegerv(GL_BLEND_SRC_RGB, &blendSrcRgb_);
  glGetIntegerv(GL_BLEND_DST_RGB, &blendDstRgb_);
  glGetIntegerv(GL_BLEND_SRC_ALPHA, &blendSrcAlpha_);
  glGetIntegerv(GL_BLEND_DST_ALPHA, &blendDstAlpha_);
  glGetIntegerv(GL_BLEND_EQUATION_RGB, &blendEquationRgb_);
  glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blendEquationAlpha_);
  blend_ = glIsEnabled(GL_BLEND);
  depthTest_ = glIsEnabled(GL_DEPTH_TEST);
  cullFace_ = glIsEnabled(GL_CULL_FACE);
  scissorTest_ = glIsEnabled(GL_SCISSOR_TEST);
  stencilTest_ = glIsEnabled(GL_STENCIL_TEST);
}

SavedGlState::~SavedGlState() {
  setEnabled(GL_BLEND, blend_);
  setEnabled(GL_DEPTH_TEST, depthTest_);
  setEnabled(GL_CULL_FACE, cullFace_);
  setEnabled(GL_SCISSOR_TEST, scissorTest_);
  setEnabled(GL_STENCIL_TEST, stencilTest_);
  glBlendFuncSeparate(GLenum(blendSrcRgb_), GLenum(blendDstRgb_), GLenum(blendSrcAlpha_),
                      GLenum(blendDstAlpha_));
  glBlendEquationSeparate(GLenum(blendEquationRgb_), GLenum(blendEquationAlpha_));
  glColorMask(colorMask_[0], colorMask_[1], colorMask_[2], colorMask_[3]);
  glPolygonMode(GL_FRONT_AND_BACK, GLenum(polygonMode_[0]));
  glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
  glBindSampler(0, GLuint(sampler0_));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, GLuint(texture0_));
  glActiveTexture(GLenum(activeTexture_));
  glBindBuffer(GL_ARRAY_BUFFER, GLuint(arrayBuffer_));
  glBindVertexArray(GLuint(vertexArray_));
  glUseProgram(GLuint(program_));
}

}  // namespace hes::render
