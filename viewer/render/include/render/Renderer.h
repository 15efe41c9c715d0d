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

struct RenderSettings {
  bool wireframe = false;
  std::uint32_t traversalMask = 0xffffffffu;
  // For comparison: the specular term and the normal map of shaders that declare
  // hes_SpecularEnabled / hes_NormalMapEnabled (AttributeLocations.h); off gives them 0.
  bool specular = true;
  bool normalMap = true;
  // GL objects of scene objects not drawn for this many frames are freed (those whose scene
  // object is gone are freed at once).
  std::uint64_t maxIdleFrames = 600;
};

struct FrameStatistics {
  std::size_t drawItems = 0;
  std::size_t drawCalls = 0;
  std::size_t programChanges = 0;
  std::size_t textureBinds = 0;
  std::uint64_t triangles = 0;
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

  void render(const sg::Node& scene, const ViewCamera& camera, const glm::ivec4& viewport);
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

  // Problems met since the last call (a shader that did not compile, an inconsistent geometry),
  // each once.
  std::vector<std::string> takeWarnings();

 private:
  explicit Renderer(ShaderLibrary shaders);

  std::unique_ptr<ProgramCache> programs_;
  std::unique_ptr<GeometryCache> geometries_;
  std::unique_ptr<TextureCache> textures_;
  DrawList list_;
  FrameStatistics stats_;
  std::uint64_t frame_ = 0;
};

}  // namespace hes::render
