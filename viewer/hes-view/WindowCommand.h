#pragma once

#include <ostream>

#include "WindowViewer.h"

namespace hes {

// Opens the window (fullscreen on the kiosk's monitor, without cursor and decorations, in kiosk
// mode; with a stereo visual for quad-buffer where the display has one, else the fallback) and
// runs the viewer in it. Returns the process exit code.
int runWindow(sg::Registry& registry, WindowRequest request, bool quadBufferRequired,
              std::ostream& out, std::ostream& err);

}  // namespace hes
