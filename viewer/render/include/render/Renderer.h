#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "render/DrawList.h"
#include "render/ShaderLibrary.h"
#include "render/ViewCamera.h"
#include "sg/nodes/Node.h"

namespace hes::render {

class ProgramCache;
class GeometryCache;
class TextureCache;
class DeferredPass;

// How meshes are shaded. Forward runs a program's fragment shader for every fragment a triangle
// covers. Deferred draws the triangles first with a shader that only notes which one covers each
// pixel, then runs the program's fragment shader once per covered pixel, its inputs interpolated
// from the vertex outputs captured by transform feedback (a "visibility buffer"): the same
// picture, and on a software rasteriser, which shades whole 4x4 blocks and so wastes most of
// them on a small triangle's edges, much less work. Automatic picks deferred on llvmpipe and
// softpipe, forward elsewhere (a GPU's forward pass is as fast as its visibility buffer).
enum class Shading { Automatic, Forward, Deferred };

// Where a haptic tip presses into the surface (world coordinates, scene units): shaders that
// declare the hes_Indent* uniforms dent the surface there as a rigid sphere of `tipRadius`
// pressed `depth` deep along `direction` dents an elastic half-space (Hertz).
struct Indentation {
  glm::dvec3 center{0.0};                // the contact point on the undented surface
  glm::dvec3 direction{0.0, 0.0, -1.0};  // the push, unit
  double depth = 0.0;                    // 0: no dent
  double tipRadius = 1.0;
};

struct RenderSettings {
  bool wireframe = false;
  std::uint32_t traversalMask = 0xffffffffu;
  // For comparison: the specular term and the normal map of shaders that declare
  // hes_SpecularEnabled / hes_NormalMapEnabled (AttributeLocations.h); off gives them 0.
  bool specular = true;
  bool normalMap = true;
  Indentation indentation;
  // GL objects of scene objects not drawn for this many frames are freed (those whose scene
  // object is gone are freed at once).
  std::uint64_t maxIdleFrames = 600;
  // Deferred shading takes geometry that is an indexed triangle list of at least
  // deferredMinTriangles triangles, drawn with a program of one vertex and one fragment shader
  // whose inputs are floats and vectors, into a single-sampled framebuffer with a 24-bit depth
  // and an 8-bit stencil buffer, with no stencil test of the caller's on and no wireframe (see
  // DeferredShaderPlan.h). Anything else is drawn forward, in the same view.
  Shading shading = Shading::Automatic;
  std::uint64_t deferredMinTriangles = 1000;
};

// Counted from beginFrame on: a stereo frame sums both eyes' draws and triangles.
struct FrameStatistics {
  std::size_t drawItems = 0;
  std::size_t drawCalls = 0;
  std::size_t programChanges = 0;
  std::size_t textureBinds = 0;
  std::uint64_t triangles = 0;
  std::size_t deferredItems = 0;  // draw items shaded deferred, summed over the views
};

// Draws a scene graph with OpenGL 3.3 core into the framebuffer bound in the context current at
// construction (an offscreen target or a window: the renderer does not care). GL objects are kept
// per scene object; make the same context current for every call and for destruction.
class Renderer {
 public:
  // Fails (with the reason) when the default program cannot be built.
  static std::variant<std::unique_ptr<Renderer>, std::string> create(
      ShaderLibrary shaders = ShaderLibrary());
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // One frame: clears the viewport (colour and depth) and draws the scene from the camera.
  void render(const sg::Node& scene, const ViewCamera& camera, const glm::ivec4& viewport);

  // The same in steps, for drawing one traversal several times (the eyes of stereo):
  // beginFrame walks the scene into the draw list and binds its states' programs and textures;
  // drawView draws that list with a view and projection into a viewport (no clear), as often as
  // asked; endFrame frees GL objects unseen for maxIdleFrames. The caller owns colour masks,
  // stencil and draw buffers between the calls. A view shaded deferred expects the viewport's
  // stencil 0 and leaves it so (it marks its meshes' pixels there while it draws them); drawn
  // into a window's framebuffer, it replaces the viewport's depth with its meshes', so it
  // expects depth cleared too. Renderer::clear does both, as every caller here uses it.
  void beginFrame(const sg::Node& scene);
  void drawView(const glm::dmat4& view, const glm::dmat4& projection, const glm::ivec4& viewport);
  // Several views at once, as drawView each in turn gives, into viewports that do not overlap
  // (side-by-side and over-under stereo). Deferred shading then runs each of its passes for
  // every view before the next pass: a software rasteriser works through each pass's views
  // together, while the caller's thread prepares the next.
  struct View {
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    glm::ivec4 viewport{0};
  };
  void drawViews(const std::vector<View>& views);
  void endFrame();
  // Clears colour and/or depth and stencil inside the viewport only (a scissored clear), under
  // the colour mask in force.
  static void clear(const glm::ivec4& viewport, const glm::vec4& color, bool clearColor = true,
                    bool clearDepth = true);
  // Waits for the GL to finish the frame (for honest frame times).
  void finish();

  RenderSettings settings;
  const FrameStatistics& lastFrame() const { return stats_; }
  // What the last frame's draw list was (for tests and statistics).
  const DrawList& drawList() const { return list_; }

  std::size_t cachedGeometries() const;
  std::size_t cachedTextures() const;
  std::size_t cachedPrograms() const;
  std::uint64_t geometryUploads() const;
  std::uint64_t textureUploads() const;
  std::string glRenderer() const;
  // Whether views are shaded deferred, as settings.shading asks and the GL allows.
  bool shadesDeferred() const;

  // Problems met since the last call (a shader that did not compile, an inconsistent geometry),
  // each once.
  std::vector<std::string> takeWarnings();

 private:
  explicit Renderer(ShaderLibrary shaders);
  struct PreparedFrame;  // the draw list turned into GL names and a draw order
  // Captures, draws and shades the deferred items for every view (one when the views cannot
  // share the passes); marks them in `deferred` for the forward pass to skip.
  void drawDeferred(const std::vector<View>& views, std::vector<bool>& deferred);
  void drawForward(const View& view, const std::vector<bool>& deferred);

  std::unique_ptr<ProgramCache> programs_;
  std::unique_ptr<GeometryCache> geometries_;
  std::unique_ptr<TextureCache> textures_;
  std::unique_ptr<DeferredPass> deferred_;  // null where the GL cannot shade deferred
  bool softwareRasterizer_ = false;
  DrawList list_;
  std::unique_ptr<PreparedFrame> prepared_;
  FrameStatistics stats_;
  std::uint64_t frame_ = 0;
};

}  // namespace hes::render
