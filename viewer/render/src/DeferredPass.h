#pragma once

#include <epoxy/gl.h>

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "GeometryCache.h"
#include "GlProgram.h"
#include "sg/state/StateSet.h"

namespace hes::render {

// GL_CULL_FACE and glCullFace for a state set's culling.
void applyFaceCulling(sg::FaceCulling culling);

// The GL side of deferred shading (DeferredShaderPlan.h) for one view:
//   1. capture(): each deferred item's vertex outputs, by transform feedback;
//   2. drawTriangles(): the items' triangles into an id texture and a depth-stencil buffer of
//      the view's size, the stencil holding the item's slot (1..255);
//   3. copyDepthTo(): that depth and stencil into the target framebuffer's viewport, so that
//      forward draws after it are hidden behind the model as they should be;
//   4. bindForResolve(): what an item's resolve program reads; the renderer then draws a
//      viewport-filling triangle at the far plane, the depth test passing where a mesh is (one
//      slot) or the stencil test passing the item's slot only (several).
class DeferredPass {
 public:
  DeferredPass() = default;
  ~DeferredPass();
  DeferredPass(const DeferredPass&) = delete;
  DeferredPass& operator=(const DeferredPass&) = delete;

  // Builds the triangle pass's program; false when the GL lacks what the pass needs.
  bool initialize();
  // Whether the framebuffer bound for drawing can take the pass: single-sampled, with a 24-bit
  // depth and an 8-bit stencil buffer to copy into, and no stencil test of the caller's on.
  static bool targetFits();

  static constexpr std::size_t kMaxItems = 255;  // slots in an 8-bit stencil

  // Runs the bound program over every vertex of `geometry` (its VAO and uniforms set) and
  // keeps the outputs for slot `slot`.
  void capture(std::size_t slot, const GlGeometry& geometry, int stride);
  struct Slot {
    const GlGeometry* geometry = nullptr;
    sg::FaceCulling culling = sg::FaceCulling::Off;
  };
  void drawTriangles(const std::vector<Slot>& slots, const glm::ivec4& viewport);
  // With `stencil` false only depth is copied (llvmpipe copies stencil through a shader, at
  // several milliseconds a frame): enough for one slot, whose resolve then passes where the
  // depth is nearer than the far plane.
  void copyDepthTo(const glm::ivec4& viewport, bool stencil);
  // Binds the id texture and slot's buffers on the last texture units and sets the resolve
  // program's hes_Deferred* uniforms (the program is in use).
  void bindForResolve(std::size_t slot, const GlProgram& resolve, const glm::ivec4& viewport);
  // Marks the end of slot's resolve draw: its capture buffer is not written again before the
  // GL has run that draw.
  void resolved(std::size_t slot);
  // Unbinds what bindForResolve bound.
  void unbindResolve();
  // A vertex array with nothing in it, for the resolve triangle (core profiles need one).
  GLuint emptyVertexArray() const { return emptyVao_; }

 private:
  struct Capture {
    GLuint buffer = 0;
    GLuint texture = 0;       // a sampler buffer over `buffer`, RGBA32F
    GLuint vao = 0;           // the captured clip positions and the geometry's index buffer
    GLuint indexTexture = 0;  // a sampler buffer over the geometry's index buffer, R32UI
    GLuint indexBuffer = 0;   // the index buffer that indexTexture and vao show
    std::size_t bytes = 0;
    int stride = 0;
    GLsync readers = nullptr;  // set after the resolve draw that reads `buffer`
  };
  // Two captures per slot, used in turn (the eyes of a stereo frame): a capture waits for the
  // resolve that read its buffer two captures ago, which has long run by then. A deferred
  // rasteriser such as llvmpipe does not wait by itself for pending readers of a transform
  // feedback target.
  static constexpr std::size_t kRing = 2;
  Capture& current(std::size_t slot) { return captures_[slot * kRing + turn_[slot]]; }
  void resize(int width, int height);

  GLuint idProgram_ = 0;
  GLuint emptyVao_ = 0;
  GLint triangleBase_ = -1;
  GLuint framebuffer_ = 0;
  GLuint idTexture_ = 0;
  GLuint depthStencil_ = 0;
  int width_ = 0;
  int height_ = 0;
  GLint target_ = 0;               // the framebuffer the view draws into
  GLint firstUnit_ = 0;            // the three units bindForResolve uses: ids, vertices, indices
  std::vector<Capture> captures_;  // kRing per slot
  std::vector<std::size_t> turn_;  // per slot, the capture in use
};

}  // namespace hes::render
