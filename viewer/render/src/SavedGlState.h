#pragma once

#include <epoxy/gl.h>

#include <array>

namespace hes::render {

// The GL state that TextOverlay::draw changes, read when constructed and put back when
// destroyed, so that whatever draws next (the renderer, a window's own drawing) finds the context
// as it left it. Texture and sampler bindings are saved for unit 0 only: the overlay uses no other.
class SavedGlState {
 public:
  SavedGlState();
  ~SavedGlState();
  SavedGlState(const SavedGlState&) = delete;
  SavedGlState& operator=(const SavedGlState&) = delete;

 private:
  GLint program_ = 0;
  GLint vertexArray_ = 0;
  GLint arrayBuffer_ = 0;
  GLint activeTexture_ = 0;
  GLint texture0_ = 0;
  GLint sampler0_ = 0;
  std::array<GLint, 4> viewport_{};
  std::array<GLint, 2> polygonMode_{};
  std::array<GLboolean, 4> colorMask_{};
  GLint blendSrcRgb_ = 0, blendDstRgb_ = 0, blendSrcAlpha_ = 0, blendDstAlpha_ = 0;
  GLint blendEquationRgb_ = 0, blendEquationAlpha_ = 0;
  GLboolean blend_ = GL_FALSE, depthTest_ = GL_FALSE, cullFace_ = GL_FALSE;
  GLboolean scissorTest_ = GL_FALSE, stencilTest_ = GL_FALSE;
};

}  // namespace hes::render
