#pragma once

#include <epoxy/gl.h>

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "GeometryCache.h"
#include "GlProgram.h"
#include "sg/state/StateSet.h"

namespace hes::render {

// GL_CULL_FACE and glCullFace for a state set's culling.
void applyFaceCulling(sg::FaceCulling culling);

// The GL side of deferred shading (DeferredShaderPlan.h) for one view:
//   1. beginView(): whether the framebuffer bound for drawing can take the pass, and how;
//   2. capture(): each deferred item's vertex outputs, by transform feedback;
//   3. drawTriangles(): the items' triangles into an id texture, the stencil holding the
//      item's slot (1..255) wherever one is nearest;
//   4. beginResolve(), then per slot bindForResolve(), the renderer's viewport-filling triangle
//      and resolved(); endResolve() restores the state the renderer draws forward with.
// The triangles' depth must end in the target's depth buffer, so that forward draws after them
// are hidden behind the meshes. Where the target is a framebuffer object with a renderbuffer
// for depth and stencil (offscreen rendering), the triangle pass draws into that renderbuffer
// itself, beside an id texture of the target's size: nothing to copy, and the depth test
// against what the target already holds. Where it is not (a window's default framebuffer, whose
// depth no framebuffer object can share), the pass has its own depth-stencil buffer of the
// view's size and copies it into the target after the triangles (llvmpipe: ~3 ms at 1280x720).
// The resolve draws where the stencil holds its slot and sets the stencil back to 0 there: the
// pass expects the viewport's stencil 0 (Renderer::clear clears it with the depth) and leaves it
// so. (One mesh on the copy path copies depth only and needs no stencil.)
class DeferredPass {
 public:
  DeferredPass() = default;
  ~DeferredPass();
  DeferredPass(const DeferredPass&) = delete;
  DeferredPass& operator=(const DeferredPass&) = delete;

  // Builds the triangle pass's program; false when the GL lacks what the pass needs.
  bool initialize();
  // Whether the framebuffer bound for drawing can take the pass: single-sampled, with depth
  // and an 8-bit stencil (a 24-bit depth where it must be copied into), and no stencil test of
  // the caller's on (interlaced stereo). Chooses between drawing into the target's depth and
  // copying into it.
  bool beginView();
  // Whether this view draws the triangles into the target's own depth (no copy).
  bool drawsIntoTarget() const { return direct_; }

  static constexpr std::size_t kMaxItems = 255;  // slots in an 8-bit stencil
  // Views whose passes run together (stereo's eyes), each with its own captures: capture
  // c = view * items + slot.
  static constexpr std::size_t kMaxViews = 2;

  // Runs the bound program over every vertex of `geometry` (its VAO and uniforms set) and
  // keeps the outputs as capture `capture`.
  void capture(std::size_t capture, const GlGeometry& geometry, int stride);
  struct Slot {
    const GlGeometry* geometry = nullptr;
    sg::FaceCulling culling = sg::FaceCulling::Off;
  };
  // Slot s's triangles from capture firstCapture + s, in the viewport (glViewport set).
  void drawTriangles(const std::vector<Slot>& slots, std::size_t firstCapture,
                     const glm::ivec4& viewport);
  // The target framebuffer bound again (the depth copied into it first, on the copy path),
  // depth writes off, and the test that passes where a slot's mesh is: the stencil's, or for
  // one mesh on the copy path the depth's.
  void beginResolve(const glm::ivec4& viewport, std::size_t slots);
  // Binds the id texture and the capture's buffers on the last texture units, sets the resolve
  // program's hes_Deferred* uniforms (the program is in use) and the stencil to pass the slot.
  void bindForResolve(std::size_t capture, std::size_t slot, const GlProgram& resolve,
                      const glm::ivec4& viewport);
  // Marks the end of the capture's resolve draw: its buffer is not written again before the GL
  // has run that draw.
  void resolved(std::size_t capture);
  // Unbinds what bindForResolve bound; the stencil test off, depth test and writes on (LESS).
  void endResolve();
  // A vertex array with nothing in it, for the resolve triangle (core profiles need one).
  GLuint emptyVertexArray() const { return emptyVao_; }

 private:
  struct Capture {
    GLuint buffer = 0;
    GLuint texture = 0;       // a sampler buffer over `buffer`, RGBA32F
    GLuint indexTexture = 0;  // a sampler buffer over the geometry's index buffer, R32UI
    GLuint vao = 0;           // the index buffer as attribute 0, for the triangle pass
    GLuint indexBuffer = 0;   // the index buffer that indexTexture and vao show
    std::size_t bytes = 0;
    int stride = 0;
    std::uint64_t triangles = 0;
    GLsync readers = nullptr;  // set after the resolve draw that reads `buffer`
  };
  // Two buffers per capture, used in turn (frame after frame): a capture waits for the resolve
  // that read its buffer two frames ago, which has long run by then. A deferred rasteriser such
  // as llvmpipe does not wait by itself for pending readers of a transform feedback target.
  static constexpr std::size_t kRing = 2;
  Capture& current(std::size_t capture) { return captures_[capture * kRing + turn_[capture]]; }

  // An id texture and the framebuffer that draws into it.
  struct Ids {
    GLuint framebuffer = 0;
    GLuint texture = 0;
    GLuint depthStencil = 0;  // the pass's own (copy path) or the target's (direct path)
    int width = 0;
    int height = 0;
  };
  // The copy path's: the view's size, with a depth-stencil buffer of its own.
  void resizeOwn(int width, int height);
  // The direct path's: the target's size, with the target's renderbuffer; false when the
  // target's depth and stencil are not one renderbuffer this GL lets a framebuffer share.
  bool attachTarget();
  static void sizeIdTexture(Ids& ids, int width, int height);

  GLuint idProgram_ = 0;
  GLuint emptyVao_ = 0;
  GLint idStride_ = -1;
  Ids own_;
  Ids directIds_;
  bool direct_ = false;
  GLint target_ = 0;               // the framebuffer the view draws into
  GLint firstUnit_ = 0;            // the three units bindForResolve uses: ids, vertices, indices
  std::vector<Capture> captures_;  // kRing per capture
  std::vector<std::size_t> turn_;  // per capture, the buffer in use
};

}  // namespace hes::render
