#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "ImageSize.h"
#include "render/Renderer.h"
#include "render/StereoSettings.h"
#include "sg/io/Registry.h"

namespace hes {

struct OffscreenRequest {
  std::vector<std::string> files;
  ImageSize size{1280, 720};
  int frames = 1;
  std::string output;     // empty: no image written
  bool specular = true;   // RenderSettings::specular (--no-specular)
  bool normalMap = true;  // RenderSettings::normalMap (--no-normal-map)
  render::Shading shading = render::Shading::Automatic;  // --shading
  render::StereoSettings stereo;  // --stereo, --eye-separation, --screen-distance, --swap-eyes
  // --quad-buffer-fallback none: quad-buffer without a stereo visual is an error (exit 1), not
  // stereo.quadBufferFallback. An offscreen framebuffer never has one.
  bool quadBufferRequired = false;
};

// Renders the files from the home view into an offscreen framebuffer (EGL surfaceless) `frames`
// times, each finished with glFinish so that its time is the GL's, writes the last frame through
// the registry's image writers, and prints the timings, frame_ms_mean and frame_ms_median last.
// In a stereo mode both eyes are drawn each frame (one scene traversal); quad-buffer has no
// stereo visual offscreen, so it says so on `err` and draws the fallback.
// Returns the process exit code.
int runOffscreen(sg::Registry& registry, const OffscreenRequest& request, std::ostream& out,
                 std::ostream& err);

}  // namespace hes
