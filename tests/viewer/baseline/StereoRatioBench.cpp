// hes-stereo-bench FILE WxH FRAMES: the side-by-side stereo against mono ratio of the issue's
// viewer target, measured by turns in one process. Each round draws one frame of every
// configuration (mono and side by side, each shaded as hes-view shades by default and forward),
// each finished with glFinish, so that all of them see the same load: on a shared machine whose
// speed wanders by a fifth from minute to minute, separate runs of hes-view compare two moments
// as much as two modes. Prints each configuration's median frame time and the ratios of the
// rates (mono time / stereo time) last.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "render/EglSurfacelessContext.h"
#include "render/FramebufferTarget.h"
#include "render/Renderer.h"
#include "render/StereoRenderer.h"
#include "render/ViewCamera.h"
#include "sg/io/Registry.h"
#include "sg/visitors/ComputeBoundsVisitor.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Configuration {
  const char* name;
  hes::render::Shading shading;
  bool sideBySide;
  std::vector<double> ms;
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: hes-stereo-bench FILE WxH FRAMES\n";
    return 2;
  }
  int width = 0, height = 0;
  if (std::sscanf(argv[2], "%dx%d", &width, &height) != 2 || width < 2 || height < 1) {
    std::cerr << "hes-stereo-bench: size '" << argv[2] << "' is not WxH\n";
    return 2;
  }
  const int frames = std::max(1, std::atoi(argv[3]));
  sg::NodeResult read = sg::Registry::instance().readNode(argv[1]);
  if (!read.ok()) {
    std::cerr << "hes-stereo-bench: " << read.message() << "\n";
    return 1;
  }
  const sg::Node& scene = *read.object();

  auto context = hes::render::EglSurfacelessContext::create();
  if (auto* why = std::get_if<std::string>(&context)) {
    std::cerr << "hes-stereo-bench: " << *why << "\n";
    return 1;
  }
  auto target = hes::render::FramebufferTarget::create(width, height);
  if (auto* why = std::get_if<std::string>(&target)) {
    std::cerr << "hes-stereo-bench: " << *why << "\n";
    return 1;
  }
  std::get<0>(target)->bind();
  auto createdRenderer = hes::render::Renderer::create();
  auto createdStereo = hes::render::StereoRenderer::create();
  if (auto* why = std::get_if<std::string>(&createdRenderer)) {
    std::cerr << "hes-stereo-bench: " << *why << "\n";
    return 1;
  }
  if (auto* why = std::get_if<std::string>(&createdStereo)) {
    std::cerr << "hes-stereo-bench: " << *why << "\n";
    return 1;
  }
  hes::render::Renderer& renderer = *std::get<0>(createdRenderer);
  hes::render::StereoRenderer& stereo = *std::get<0>(createdStereo);

  // As hes-view --offscreen draws: mono through Renderer::render, side by side through the
  // stereo renderer with the default settings, both from the home view of the whole frame.
  const glm::ivec4 viewport(0, 0, width, height);
  hes::render::ViewCamera camera;
  camera.home(sg::computeBound(scene), double(width) / double(height));
  hes::render::StereoSettings sideBySide;
  sideBySide.mode = hes::render::StereoMode::SideBySide;

  std::vector<Configuration> configurations = {
      {"mono", hes::render::Shading::Automatic, false, {}},
      {"side-by-side", hes::render::Shading::Automatic, true, {}},
      {"mono --shading forward", hes::render::Shading::Forward, false, {}},
      {"side-by-side --shading forward", hes::render::Shading::Forward, true, {}},
  };
  const auto draw = [&](const Configuration& c) {
    renderer.settings.shading = c.shading;
    if (c.sideBySide)
      stereo.render(renderer, scene, camera, viewport, sideBySide);
    else
      renderer.render(scene, camera, viewport);
    renderer.finish();
  };
  for (const Configuration& c : configurations)  // uploads and shader compiles, untimed
    draw(c);
  draw(configurations.front());
  const std::string shading = renderer.lastFrame().deferredItems > 0 ? "deferred" : "forward";
  const std::uint64_t triangles = renderer.lastFrame().triangles;

  for (int round = 0; round < frames; ++round) {
    for (Configuration& c : configurations) {
      const auto start = Clock::now();
      draw(c);
      c.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
  }

  std::cout << "renderer: " << renderer.glRenderer() << "\n"
            << "size: " << width << "x" << height << "\n"
            << "triangles: " << triangles << "\n"
            << "shading: " << shading << "\n"
            << "rounds: " << frames << "\n"
            << std::fixed << std::setprecision(3);
  for (const Configuration& c : configurations)
    std::cout << "frame_ms_median " << c.name << ": " << median(c.ms) << "\n";
  std::cout << "side_by_side_ratio: " << median(configurations[0].ms) / median(configurations[1].ms)
            << "\n"
            << "side_by_side_ratio_forward: "
            << median(configurations[2].ms) / median(configurations[3].ms) << "\n";
  return 0;
}
