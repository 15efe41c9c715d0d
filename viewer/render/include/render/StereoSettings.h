#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace hes::render {

enum class StereoMode {
  Mono,
  Anaglyph,    // left eye in red, right eye in green and blue (red-cyan glasses)
  SideBySide,  // left eye in the left half, right eye in the right half
  OverUnder,   // left eye in the top half
  Interlaced,  // rows alternate, the top row the left eye's (a row-interlaced display)
  QuadBuffer,  // GL_BACK_LEFT and GL_BACK_RIGHT of a stereo visual (shutter glasses)
};

// How the two eyes are placed, as osg::DisplaySettings describes a screen: the viewer's eyes
// `eyeSeparation` apart, `screenDistance` from a screen (metres; OpenSceneGraph's defaults). The
// ratio of the two is what counts: the eyes of the scene are moved apart by eyeSeparation *
// fusionDistance / screenDistance, so that the plane at the fusion distance lies on the screen.
struct StereoSettings {
  StereoMode mode = StereoMode::Mono;
  double eyeSeparation = 0.05;  // osg::DisplaySettings default; negative swaps the eyes too
  double screenDistance = 0.5;  // osg::DisplaySettings default
  bool swapEyes = false;        // for glasses worn the other way round or crossed viewing
  // Side-by-side and over-under: false (OSG's default) draws the whole frame's view squeezed
  // into each half, the frame-compatible format a 3D TV or projector stretches back, at the
  // cost of one mono frame; true gives each half its own aspect (OSG's
  // splitStereoAutoAdjustAspectRatio), for displays that show the halves unstretched; each eye
  // then shades as many pixels as a mono frame of that half.
  bool splitOwnAspect = false;
  // What quad-buffer stereo draws when the framebuffer has no left and right back buffers.
  StereoMode quadBufferFallback = StereoMode::Anaglyph;

  bool stereo() const { return mode != StereoMode::Mono; }
};

// "mono", "anaglyph", "side-by-side", "over-under", "interlaced", "quad-buffer"; nothing for
// anything else.
std::optional<StereoMode> parseStereoMode(std::string_view name);
std::string_view stereoModeName(StereoMode mode);
// The names parseStereoMode takes, joined by ", " (for messages).
std::string stereoModeNames();

}  // namespace hes::render
