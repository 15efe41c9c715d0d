#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ClinicFlow.h"
#include "GlfwWindow.h"
#include "HapticCursor.h"
#include "HapticSession.h"
#include "interact/InputScript.h"
#include "interact/KioskController.h"
#include "interact/TrackballManipulator.h"
#include "render/Renderer.h"
#include "render/StereoRenderer.h"
#include "render/StereoSettings.h"
#include "render/TextOverlay.h"
#include "render/ViewCamera.h"
#include "sg/io/Registry.h"
#include "sg/nodes/Group.h"

namespace hes {

struct WindowRequest {
  std::vector<std::string> files;
  WindowOptions window;
  bool specular = true;
  bool normalMap = true;
  render::Shading shading = render::Shading::Automatic;
  render::StereoSettings stereo;
  std::optional<interact::InputScript> script;
  std::string screenshotPrefix = "hes-view-screenshot-";  // c writes PREFIX<N>.png
  // A haptic device URI (--haptic sim, hid[:VID:PID]); empty for none.
  std::string haptic;
  // The patient's own liver stiffness (--stiffness-kpa, or 3 x --shear-kpa), for every
  // HapticNode of the scene in place of the file's; nullopt keeps the file's.
  std::optional<double> stiffnessKPa;
  // Kiosk mode: its settings; nullopt for the ordinary viewer.
  std::optional<interact::KioskConfig> kiosk;
  // The clinic flow (--dicom, --volume, --case): the series' slices to place seeds on, then the
  // model the run makes from them; nullopt to show `files`.
  std::optional<ClinicRequest> clinic;
};

// The windowed viewer: one scene in a GLFW window, a trackball manipulator, osgviewer's keys,
// statistics and help over the model, stereo, screenshots; in kiosk mode the KioskController
// decides what input does. Call run() on the thread that created the window.
class WindowViewer {
 public:
  WindowViewer(sg::Registry& registry, WindowRequest request, std::ostream& out, std::ostream& err);
  ~WindowViewer();
  // Loads the files; false (with the reason on err) when they fail and this is no kiosk.
  bool load();
  // Runs until Esc, the window's close button, a script's quit or the kiosk's exit chord;
  // returns the exit code.
  int run(GlfwWindow& window);
  const WindowRequest& request() const { return request_; }
  WindowRequest& request() { return request_; }

 private:
  bool setUpGl();
  void handle(const interact::InputEvent& event, double now);
  void handleViewerKey(const interact::InputEvent& event, double now);
  void handleCharacter(unsigned character);
  void runScript(double now);
  void applyKioskActions(double now);
  void watchKioskModel(double now);
  bool loadScene(const std::vector<std::string>& files, std::string& why);
  void setHealth(const interact::HealthKey& health, double now);
  void drawFrame(double now);
  void drawOverlay(int width, int height, double now);
  void drawSlices(int width, int height, double now);
  void finishFrame(int width, int height);
  void takeScreenshot(const std::string& path, int width, int height);
  void showMessage(const std::string& text, double now);
  bool animating() const;
  bool startHaptics(double now);
  void updateHaptics(double now);
  void placeSimulatedTip();
  void sceneChanged();
  void handleClinic(const interact::InputEvent& event, double now);
  void pollClinic(double now);
  void backToSlices(double now);

  sg::Registry& registry_;
  WindowRequest request_;
  GlfwWindow* windowPointer_ = nullptr;
  GlfwWindow& window() { return *windowPointer_; }
  std::ostream& out_;
  std::ostream& err_;

  sg::ref_ptr<sg::Group> scene_;
  sg::ref_ptr<sg::Group> displayRoot_;  // the scene and the haptic cursor
  sg::BoundingBox bound_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::StereoRenderer> stereo_;
  std::unique_ptr<render::TextOverlay> overlay_;
  render::ViewCamera camera_;
  interact::TrackballManipulator manipulator_;
  std::unique_ptr<interact::KioskController> kiosk_;
  std::unique_ptr<HapticSession> haptic_;
  std::unique_ptr<HapticCursor> cursor_;
  bool hapticLostReported_ = false;
  std::unique_ptr<ClinicFlow> clinic_;
  bool showingSlices_ = false;  // the clinic flow's seed view, not the model
  // A script's `await`: its clock stops while the run goes; the steps taken with it wait too.
  bool scriptAwaiting_ = false;
  double awaitStart_ = 0.0;
  std::deque<interact::ScriptStep> deferredSteps_;
  glm::dvec2 cursorPosition_{0.0};

  int statistics_ = 0;  // 0 off, 1 frame rate, 2 the whole panel (s cycles, as osgviewer)
  bool help_ = false;
  bool redraw_ = true;
  bool quit_ = false;
  bool quitAfterFrame_ = false;
  bool stereoFallbackReported_ = false;
  std::string pendingLoadMessage_;
  int screenshots_ = 0;
  std::vector<std::string> pendingScreenshots_;
  std::string message_;
  double messageUntil_ = 0.0;
  std::deque<double> frameMs_;
  double lastFrameStart_ = -1.0;
  double scriptStart_ = -1.0;
  // Kiosk: the model file and its last seen modification time, checked once a second.
  std::string modelFile_;
  std::int64_t modelStamp_ = 0;
  double nextModelCheck_ = 0.0;
};

}  // namespace hes
