#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <variant>

#include "render/Renderer.h"
#include "render/StereoCameras.h"
#include "render/StereoSettings.h"
#include "render/ViewCamera.h"
#include "sg/nodes/Node.h"

namespace hes::render {

// Draws one frame in a stereo mode with a Renderer, walking the scene once for both eyes
// (Renderer::beginFrame, then drawView per eye). Into the framebuffer bound in the context
// current at creation; interlaced needs a stencil buffer (FramebufferTarget has one; ask a
// window for 8 stencil bits), quad-buffer a stereo visual (else it draws settings'
// quadBufferFallback). A window loop calls, per frame:
//   stereo->render(*renderer, *scene, camera, viewport, settings); then swaps buffers.
class StereoRenderer {
 public:
  // Builds the small program that writes the interlaced row mask; fails with the reason.
  static std::variant<std::unique_ptr<StereoRenderer>, std::string> create();
  ~StereoRenderer();
  StereoRenderer(const StereoRenderer&) = delete;
  StereoRenderer& operator=(const StereoRenderer&) = delete;

  void render(Renderer& renderer, const sg::Node& scene, const ViewCamera& camera,
              const glm::ivec4& viewport, const StereoSettings& settings);
  // What the last render() drew: settings.mode, or the fallback of a quad-buffer request.
  StereoMode lastMode() const { return lastMode_; }

  // Whether the bound draw framebuffer has left and right back buffers (GL_STEREO).
  static bool quadBufferAvailable();
  // The mode drawn for settings where quad-buffer is or is not available.
  static StereoMode effectiveMode(const StereoSettings& settings, bool quadBuffer);
  // The part of `viewport` an eye draws into in `mode`: a half in side-by-side (left eye on the
  // left) and over-under (left eye on top), the whole otherwise. GL coordinates (y up).
  // Its projection has the aspect of that part with StereoSettings::splitOwnAspect, of the
  // whole viewport without.
  static glm::ivec4 eyeViewport(StereoMode mode, Eye eye, const glm::ivec4& viewport);

 private:
  StereoRenderer() = default;
  void drawRowMask(const glm::ivec4& viewport);

  unsigned program_ = 0;
  unsigned vao_ = 0;
  int originLocation_ = -1;
  int heightLocation_ = -1;
  StereoMode lastMode_ = StereoMode::Mono;
};

}  // namespace hes::render
