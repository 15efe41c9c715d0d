#include "OffscreenCommand.h"

#include <chrono>
#include <iomanip>

#include "FrameTimes.h"
#include "OffscreenGl.h"
#include "SceneFiles.h"
#include "render/Renderer.h"
#include "render/StereoRenderer.h"
#include "render/ViewCamera.h"
#include "sg/visitors/ComputeBoundsVisitor.h"

namespace hes {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void printWarnings(render::Renderer& renderer, std::ostream& err) {
  for (const std::string& warning : renderer.takeWarnings())
    err << "hes-view: warning: " << warning << "\n";
}

}  // namespace

int runOffscreen(sg::Registry& registry, const OffscreenRequest& request, std::ostream& out,
                 std::ostream& err) {
  const auto loadStart = Clock::now();
  sg::ref_ptr<sg::Group> scene = loadSceneFiles(registry, request.files, err);
  if (!scene) return 1;
  const double loadMs = msSince(loadStart);

  std::unique_ptr<OffscreenGl> gl = OffscreenGl::create(request.size, err);
  if (!gl) return 1;
  render::Renderer& renderer = *gl->renderer;
  renderer.settings.specular = request.specular;
  renderer.settings.normalMap = request.normalMap;
  renderer.settings.shading = request.shading;
  render::FramebufferTarget& fbo = *gl->target;
  const glm::ivec4 viewport(0, 0, request.size.width, request.size.height);

  const render::StereoSettings& stereo = request.stereo;
  std::unique_ptr<render::StereoRenderer> stereoRenderer;
  render::StereoMode mode = render::StereoMode::Mono;
  if (stereo.stereo()) {
    const bool quadBuffer = render::StereoRenderer::quadBufferAvailable();
    if (stereo.mode == render::StereoMode::QuadBuffer && !quadBuffer) {
      if (request.quadBufferRequired) {
        err << "hes-view: quad-buffer stereo needs a stereo (left and right back buffer) visual;"
               " offscreen rendering has none, and --quad-buffer-fallback is none\n";
        return 1;
      }
      err << "hes-view: offscreen rendering has no quad-buffer (stereo) visual: drawing "
          << render::stereoModeName(render::StereoRenderer::effectiveMode(stereo, false))
          << " instead (--quad-buffer-fallback)\n";
    }
    mode = render::StereoRenderer::effectiveMode(stereo, quadBuffer);
    auto createdStereo = render::StereoRenderer::create();
    if (auto* why = std::get_if<std::string>(&createdStereo)) {
      err << "hes-view: " << *why << "\n";
      return 1;
    }
    stereoRenderer = std::move(std::get<std::unique_ptr<render::StereoRenderer>>(createdStereo));
  }
  // The home view fits the model into what an eye's projection covers: the whole frame, or its
  // half when split modes give each half its own aspect.
  const glm::ivec4 eyeArea =
      stereo.splitOwnAspect ? render::StereoRenderer::eyeViewport(mode, render::Eye::Left, viewport)
                            : viewport;
  render::ViewCamera camera;
  camera.home(sg::computeBound(*scene), double(eyeArea.z) / double(eyeArea.w));
  const auto frame = [&] {
    if (stereoRenderer)
      stereoRenderer->render(renderer, *scene, camera, viewport, stereo);
    else
      renderer.render(*scene, camera, viewport);
    renderer.finish();
  };

  // The first frame uploads buffers, textures and programs: timed on its own.
  const auto firstStart = Clock::now();
  frame();
  const double firstMs = msSince(firstStart);
  printWarnings(renderer, err);

  FrameTimes times;
  for (int i = 0; i < request.frames; ++i) {
    const auto start = Clock::now();
    frame();
    times.ms.push_back(msSince(start));
  }
  printWarnings(renderer, err);

  if (!request.output.empty()) {
    sg::WriteResult written = registry.writeImage(*fbo.readImage(), request.output);
    if (!written.ok()) {
      err << "hes-view: " << written.message() << "\n";
      return 1;
    }
  }
  const render::FrameStatistics& stats = renderer.lastFrame();
  out << "renderer: " << renderer.glRenderer() << "\n"
      << "size: " << request.size.width << "x" << request.size.height << "\n"
      << "stereo: " << render::stereoModeName(mode) << "\n";
  if (mode != stereo.mode)
    out << "stereo_requested: " << render::stereoModeName(stereo.mode) << "\n";
  if (stereo.stereo())
    out << "eye_separation: " << stereo.eyeSeparation << "\n"
        << "screen_distance: " << stereo.screenDistance << "\n"
        << "swap_eyes: " << (stereo.swapEyes ? "yes" : "no") << "\n"
        << "split_aspect: " << (stereo.splitOwnAspect ? "eye" : "frame") << "\n";
  out << "shading: " << (stats.deferredItems > 0 ? "deferred" : "forward") << "\n"
      << "triangles: " << stats.triangles << "\n"
      << "draw_calls: " << stats.drawCalls << "\n"
      << std::fixed << std::setprecision(3) << "load_ms: " << loadMs << "\n"
      << "first_frame_ms: " << firstMs << "\n"
      << "frames: " << times.ms.size() << "\n"
      << "frame_ms_mean: " << times.mean() << "\n"
      << "frame_ms_median: " << times.median() << "\n";
  return 0;
}

}  // namespace hes
