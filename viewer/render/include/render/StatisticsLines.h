#pragma once

#include <string>
#include <vector>

#include "render/Renderer.h"

namespace hes::render {

// What the statistics panel (osgviewer's 's' key) says about a frame: its time and rate, and
// what the renderer drew. `frameMs` is the caller's measure (a mean over recent frames, say).
std::vector<std::string> statisticsLines(const FrameStatistics& frame, double frameMs);

}  // namespace hes::render
