#include "WindowCommand.h"

namespace hes {

int runWindow(sg::Registry& registry, WindowRequest request, bool quadBufferRequired,
              std::ostream& out, std::ostream& err) {
  WindowOptions& options = request.window;
  if (request.kiosk) {
    options.fullscreenMonitor = request.kiosk->monitor;
    options.decorated = false;
    options.cursorHidden = true;
  }
  options.quadBufferStereo = request.stereo.mode == render::StereoMode::QuadBuffer;
  WindowViewer viewer(registry, std::move(request), out, err);
  // Files first: one that fails costs no window (a kiosk goes on and says so on screen).
  if (!viewer.load()) return 1;

  WindowRequest& settings = viewer.request();
  auto made = GlfwWindow::create(settings.window);
  if (std::holds_alternative<std::string>(made) && settings.window.quadBufferStereo) {
    const std::string why = std::get<std::string>(made);
    if (quadBufferRequired) {
      err << "hes-view: " << why << "\n";
      return 1;
    }
    err << "hes-view: " << why << "; drawing "
        << render::stereoModeName(settings.stereo.quadBufferFallback)
        << " instead (--quad-buffer-fallback)\n";
    settings.stereo.mode = settings.stereo.quadBufferFallback;
    settings.window.quadBufferStereo = false;
    made = GlfwWindow::create(settings.window);
  }
  if (auto* why = std::get_if<std::string>(&made)) {
    err << "hes-view: " << *why << "\n";
    return 1;
  }
  return viewer.run(*std::get<std::unique_ptr<GlfwWindow>>(made));
}

}  // namespace hes
