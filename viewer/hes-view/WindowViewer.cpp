#include "WindowViewer.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "SceneFiles.h"
#include "interact/Keys.h"
#include "render/ScreenCapture.h"
#include "render/StatisticsLines.h"
#include "sg/core/Visitor.h"
#include "sg/nodes/HapticNode.h"
#include "sg/nodes/TissuePresets.h"
#include "sg/visitors/ComputeBoundsVisitor.h"

namespace hes {
namespace {

namespace key = interact::key;
using Type = interact::InputEvent::Type;

constexpr std::size_t kFramesAveraged = 30;
constexpr double kModelCheckSeconds = 1.0;
// GLFW_KEY_KP_ADD and GLFW_KEY_KP_SUBTRACT.
constexpr int kKeypadAdd = 334;
constexpr int kKeypadSubtract = 333;

const std::vector<std::string>& helpLines() {
  static const std::vector<std::string> lines = {
      "hes-view keys",
      "",
      "left drag       rotate",
      "middle drag     pan (also ctrl or shift + left)",
      "right drag      zoom (also the wheel)",
      "space           home view",
      "f               fullscreen",
      "w               wireframe",
      "s               statistics (cycles)",
      "n               normal map on/off",
      "p               specular term on/off",
      "v               stereo mode (cycles)",
      "1 to 5          stiffness: F0 F2 F3 F4 F4+",
      "+ / -           eye separation",
      "[ / ]           screen distance",
      "e               swap eyes",
      "c               screenshot",
      "b               back to the slices (after a run from them)",
      "? or h          this help",
      "Esc             quit",
  };
  return lines;
}

// The seed view's keys (? or h over the slices).
const std::vector<std::string>& seedHelpLines() {
  static const std::vector<std::string> lines = {
      "hes-view keys: the seed view",
      "",
      "click a slice       place a seed there (three)",
      "drag a seed         move it",
      "right click a seed  remove it (Backspace: the last)",
      "wheel, PgUp/PgDn    next / previous slice",
      "shift or right drag window and level",
      "r                   window and level reset",
      "Left / Right        lower threshold down / up",
      "Down / Up           upper threshold down / up",
      "  with shift        ten times the step",
      "t                   tint on/off",
      "Enter               run the pipeline",
      "Esc                 cancel the run; quit",
      "c                   screenshot",
      "? or h              this help",
  };
  return lines;
}

// Sets the material of every haptic node under a node.
class SetMaterialVisitor : public sg::Visitor {
 public:
  explicit SetMaterialVisitor(const sg::TissueMaterial& material) : material_(material) {}
  using sg::Visitor::apply;
  void apply(sg::Group& group) override { traverse(group); }
  void apply(sg::HapticNode& node) override {
    node.material = material_;
    ++count;
    traverse(node);
  }
  int count = 0;

 private:
  sg::TissueMaterial material_;
};

std::int64_t modificationStamp(const std::string& file) {
  std::error_code ec;
  const auto time = std::filesystem::last_write_time(file, ec);
  if (ec) return 0;
  return std::int64_t(time.time_since_epoch().count());
}

std::string formatted(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

render::StereoMode nextStereoMode(render::StereoMode mode) {
  using M = render::StereoMode;
  switch (mode) {
    case M::Mono:
      return M::Anaglyph;
    case M::Anaglyph:
      return M::SideBySide;
    case M::SideBySide:
      return M::OverUnder;
    case M::OverUnder:
      return M::Interlaced;
    case M::Interlaced:
      return M::QuadBuffer;
    case M::QuadBuffer:
      return M::Mono;
  }
  return M::Mono;
}

}  // namespace

WindowViewer::WindowViewer(sg::Registry& registry, WindowRequest request, std::ostream& out,
                           std::ostream& err)
    : registry_(registry), request_(std::move(request)), out_(out), err_(err) {}

WindowViewer::~WindowViewer() = default;

bool WindowViewer::loadScene(const std::vector<std::string>& files, std::string& why) {
  std::ostringstream messages;
  sg::ref_ptr<sg::Group> scene = loadSceneFiles(registry_, files, messages);
  if (!scene) {
    why = messages.str();
    while (!why.empty() && why.back() == '\n')
      why.pop_back();
    return false;
  }
  err_ << messages.str();
  scene_ = scene;
  bound_ = sg::computeBound(*scene_);
  return true;
}

bool WindowViewer::load() {
  if (request_.clinic) {
    clinic_ = ClinicFlow::open(registry_, *request_.clinic, err_);
    if (!clinic_) return false;
    scene_ = sg::Group::create();
    bound_ = sg::BoundingBox();
    showingSlices_ = true;
    return true;
  }
  std::vector<std::string> files = request_.files;
  if (request_.kiosk && !request_.kiosk->model.empty()) files = {request_.kiosk->model.string()};
  if (request_.kiosk) {
    modelFile_ = files.empty() ? std::string() : files.front();
    modelStamp_ = modificationStamp(modelFile_);
  }
  std::string why;
  if (loadScene(files, why)) return true;
  if (!request_.kiosk) {
    err_ << why << "\n";
    return false;
  }
  // A kiosk keeps running: it says what went wrong and waits for a file it can show.
  err_ << why << "\n";
  scene_ = sg::Group::create();
  bound_ = sg::BoundingBox();
  pendingLoadMessage_ = "Could not load " + std::filesystem::path(modelFile_).filename().string();
  return true;
}

bool WindowViewer::setUpGl() {
  auto made = render::Renderer::create();
  if (auto* why = std::get_if<std::string>(&made)) {
    err_ << "hes-view: " << *why << "\n";
    return false;
  }
  renderer_ = std::move(std::get<std::unique_ptr<render::Renderer>>(made));
  renderer_->settings.specular = request_.specular;
  renderer_->settings.normalMap = request_.normalMap;
  renderer_->settings.shading = request_.shading;
  auto stereo = render::StereoRenderer::create();
  if (auto* why = std::get_if<std::string>(&stereo)) {
    err_ << "hes-view: " << *why << "\n";
    return false;
  }
  stereo_ = std::move(std::get<std::unique_ptr<render::StereoRenderer>>(stereo));
  int width = 0, height = 0;
  window().framebufferSize(width, height);
  // Text at a size people read from a kiosk's distance too: 1/40 of the height, 14 px at least.
  auto overlay = render::TextOverlay::create(std::max(14, height / 40));
  if (auto* why = std::get_if<std::string>(&overlay)) {
    err_ << "hes-view: " << (clinic_ ? "" : "warning: ") << "no on-screen text: " << *why << "\n";
    if (clinic_) return false;  // the seed view's figures are text
  } else {
    overlay_ = std::move(std::get<std::unique_ptr<render::TextOverlay>>(overlay));
  }
  return true;
}

int WindowViewer::run(GlfwWindow& target) {
  windowPointer_ = &target;
  if (!setUpGl()) return 1;
  int windowWidth = 0, windowHeight = 0;
  window().windowSize(windowWidth, windowHeight);
  manipulator_.setViewport(std::max(1, windowWidth), std::max(1, windowHeight));
  manipulator_.fovyDegrees = camera_.fovyDegrees;
  manipulator_.home(bound_, manipulator_.aspect());
  if (clinic_) {
    int width = 0, height = 0;
    window().framebufferSize(width, height);
    clinic_->view().resize(std::max(1, width), std::max(1, height));
  }
  const double start = window().time();
  if (request_.kiosk)
    kiosk_ = std::make_unique<interact::KioskController>(*request_.kiosk, manipulator_, start);
  if (!pendingLoadMessage_.empty()) showMessage(pendingLoadMessage_, start);
  // In the clinic flow the device starts with the model, once the run has made it.
  if (!request_.haptic.empty() && !showingSlices_ && !startHaptics(start)) {
    overlay_.reset();
    stereo_.reset();
    renderer_.reset();
    return 1;
  }
  sceneChanged();

  while (!quit_ && !window().shouldClose()) {
    // Wait for input when nothing moves; a kiosk and a script always run on.
    const bool busy = redraw_ || animating();
    // A run in the background redraws its progress ten times a second, leaving the CPU to it.
    const bool running = clinic_ && clinic_->job().running();
    for (const interact::InputEvent& event :
         window().pollEvents(busy ? 0.0 : (running ? 0.1 : 0.25)))
      handle(event, event.time);
    for (unsigned c : window().takeCharacters())
      handleCharacter(c);
    const double now = window().time();
    if (request_.script) runScript(now);
    pollClinic(now);
    if (kiosk_) {
      watchKioskModel(now);
      kiosk_->update(now);
    } else {
      manipulator_.update(now);
    }
    updateHaptics(now);
    if (!redraw_ && !animating()) continue;
    drawFrame(now);
  }
  if (haptic_) {
    out_ << "haptic_ticks: " << haptic_->loopTicks() << "\n"
         << "haptic_contact_ticks: " << haptic_->contactTicks() << "\n"
         << formatted("haptic_max_force_n: %.3f", haptic_->maxForceN()) << "\n";
  }
  haptic_.reset();  // stops the servo loop (zero force) before the window goes
  // GL objects go while their context is current: the window closes after this returns.
  overlay_.reset();
  stereo_.reset();
  renderer_.reset();
  return 0;
}

bool WindowViewer::animating() const {
  return kiosk_ || haptic_ || request_.script || statistics_ > 0 || manipulator_.thrown() ||
         manipulator_.animating() || !message_.empty();
}

void WindowViewer::handle(const interact::InputEvent& event, double now) {
  redraw_ = true;
  if (event.type == Type::Resize) {
    int w = 0, h = 0;
    window().windowSize(w, h);
    manipulator_.setViewport(std::max(1, w), std::max(1, h));
    if (clinic_) {
      int width = 0, height = 0;
      window().framebufferSize(width, height);
      clinic_->view().resize(std::max(1, width), std::max(1, height));
    }
    return;
  }
  if (showingSlices_) {
    handleClinic(event, now);
    return;
  }
  if (kiosk_) {
    const interact::KioskAction action = kiosk_->handle(event);
    switch (action.type) {
      case interact::KioskAction::Type::Swallow:
        return;
      case interact::KioskAction::Type::Exit:
        quit_ = true;
        return;
      case interact::KioskAction::Type::SetHealth:
        setHealth(*action.health, now);
        return;
      case interact::KioskAction::Type::PassThrough:
        break;
    }
  }
  if (event.isKey()) {
    if (event.type == Type::KeyPress) handleViewerKey(event, now);
    if (event.key == key::Space) manipulator_.handle(event);
    return;
  }
  // With the simulated device the mouse is the hand: moving it moves the tip, the wheel pushes
  // the tip in (so it does not zoom); dragging still turns the model.
  if (haptic_ && haptic_->simulated()) {
    if (event.type == Type::Scroll) {
      haptic_->pushSimulatedTip(event.scrollY);
      return;
    }
    if (event.type == Type::MouseMove || event.type == Type::ButtonPress)
      cursorPosition_ = glm::dvec2(event.x, event.y);
  }
  manipulator_.handle(event);
}

void WindowViewer::handleViewerKey(const interact::InputEvent& event, double now) {
  render::StereoSettings& stereo = request_.stereo;
  switch (event.key) {
    case key::Escape:
      quit_ = true;
      break;
    case key::F:
      window().setFullscreen(!window().fullscreen(), request_.window.fullscreenMonitor < 0
                                                         ? 0
                                                         : request_.window.fullscreenMonitor);
      break;
    case key::A + ('w' - 'a'):
      renderer_->settings.wireframe = !renderer_->settings.wireframe;
      break;
    case key::A + ('s' - 'a'):
      statistics_ = (statistics_ + 1) % 3;
      break;
    case key::A + ('n' - 'a'):
      renderer_->settings.normalMap = !renderer_->settings.normalMap;
      showMessage(std::string("Normal map ") + (renderer_->settings.normalMap ? "on" : "off"), now);
      break;
    case key::A + ('p' - 'a'):
      renderer_->settings.specular = !renderer_->settings.specular;
      showMessage(std::string("Specular term ") + (renderer_->settings.specular ? "on" : "off"),
                  now);
      break;
    case key::A + ('c' - 'a'):
      pendingScreenshots_.push_back(request_.screenshotPrefix + std::to_string(screenshots_++) +
                                    ".png");
      break;
    case key::A + ('h' - 'a'):
      help_ = !help_;
      break;
    case key::A + ('b' - 'a'):
      if (clinic_) backToSlices(now);
      break;
    case key::A + ('e' - 'a'):
      stereo.swapEyes = !stereo.swapEyes;
      showMessage(std::string("Eyes ") + (stereo.swapEyes ? "swapped" : "not swapped"), now);
      break;
    case key::A + ('v' - 'a'):
      stereo.mode = nextStereoMode(stereo.mode);
      showMessage("Stereo: " + std::string(render::stereoModeName(stereo.mode)), now);
      break;
    case key::Equal:  // '+' is shift and '=' on most keyboards
    case kKeypadAdd:
    case key::Minus:
    case kKeypadSubtract: {
      const bool more = event.key == key::Equal || event.key == kKeypadAdd;
      const double factor = more ? 1.25 : 1.0 / 1.25;
      stereo.eyeSeparation *= factor;
      showMessage("Eye separation " + formatted("%.4f m", stereo.eyeSeparation), now);
      break;
    }
    case key::LeftBracket:
    case key::RightBracket: {
      const double factor = event.key == key::RightBracket ? 1.25 : 1.0 / 1.25;
      stereo.screenDistance = std::clamp(stereo.screenDistance * factor, 0.01, 100.0);
      showMessage("Screen distance " + formatted("%.3f m", stereo.screenDistance), now);
      break;
    }
    default:
      // 1 to 5: the fibrosis presets in their order, as a kiosk's default health keys.
      if (event.key >= key::D0 + 1 && event.key <= key::D0 + 5) {
        const auto& presets = sg::tissuePresets();
        const std::size_t index = std::size_t(event.key - key::D0 - 1);
        if (index < presets.size()) {
          interact::HealthKey health;
          health.preset = presets[index].name;
          health.youngsModulusKPa = presets[index].youngsModulusKPa;
          setHealth(health, now);
        }
      }
      break;
  }
}

void WindowViewer::handleCharacter(unsigned character) {
  if (kiosk_) return;
  if (character == '?') {
    help_ = !help_;
    redraw_ = true;
  }
}

void WindowViewer::runScript(double now) {
  if (scriptStart_ < 0.0) scriptStart_ = now;
  const bool running = clinic_ && clinic_->job().running();
  if (scriptAwaiting_) {
    if (running) return;
    scriptAwaiting_ = false;
    scriptStart_ += now - awaitStart_;
  }
  std::deque<interact::ScriptStep> steps = std::exchange(deferredSteps_, {});
  for (interact::ScriptStep& step : request_.script->takeDue(now - scriptStart_))
    steps.push_back(std::move(step));
  while (!steps.empty()) {
    const interact::ScriptStep step = steps.front();
    steps.pop_front();
    switch (step.kind) {
      case interact::ScriptStep::Kind::Event: {
        interact::InputEvent event = step.event;
        event.time = now;
        handle(event, now);
        break;
      }
      case interact::ScriptStep::Kind::Character:
        handleCharacter(step.character);
        break;
      case interact::ScriptStep::Kind::Screenshot:
        pendingScreenshots_.push_back(step.path);
        break;
      case interact::ScriptStep::Kind::Await:
        if (clinic_ && clinic_->job().running()) {
          scriptAwaiting_ = true;
          awaitStart_ = now;
          deferredSteps_ = std::move(steps);
          redraw_ = true;
          return;
        }
        break;
      case interact::ScriptStep::Kind::Quit:
        // Screenshots asked for at the same time are taken by the last frame.
        quitAfterFrame_ = true;
        break;
    }
  }
  redraw_ = true;
}

void WindowViewer::handleClinic(const interact::InputEvent& event, double now) {
  LiverJobThread& job = clinic_->job();
  if (event.type == Type::KeyPress) {
    switch (event.key) {
      case key::Escape:
        if (job.running()) {
          job.cancel();
          showMessage("Cancelling the run", now);
        } else {
          quit_ = true;
        }
        return;
      case key::A + ('c' - 'a'):
      case key::A + ('h' - 'a'):
      case key::F:
        handleViewerKey(event, now);
        return;
      default:
        break;
    }
  }
  if (job.running() && event.isKey()) return;  // the choice is fixed while it runs
  // The view lays its panes out in framebuffer pixels (what it draws into); the cursor comes in
  // window coordinates, which differ on a scaled (HiDPI) display.
  interact::InputEvent scaled = event;
  int w = 0, h = 0, fw = 0, fh = 0;
  window().windowSize(w, h);
  window().framebufferSize(fw, fh);
  if (w > 0 && h > 0) {
    scaled.x *= double(fw) / w;
    scaled.y *= double(fh) / h;
  }
  if (clinic_->view().handle(scaled) == seeds::SeedAction::Run) {
    std::string why;
    if (clinic_->start(why)) {
      out_ << "clinic_run: started\n";
      showMessage("Running the pipeline", now);
    } else {
      showMessage(why, now);
    }
  }
}

void WindowViewer::pollClinic(double now) {
  if (!clinic_) return;
  LiverJobThread& job = clinic_->job();
  if (job.running()) {
    redraw_ = true;
    return;
  }
  std::optional<liver::LiverJobResult> result = job.takeResult();
  if (!result) return;
  redraw_ = true;
  if (result->cancelled) {
    out_ << "clinic_run: cancelled\n";
    showMessage("Run cancelled: nothing was written", now);
    return;
  }
  if (result->error) {
    out_ << "clinic_run: failed\n";
    err_ << "hes-view: " << result->error->format() << "\n";
    showMessage("The run failed: " + result->error->message, now);
    return;
  }
  out_ << "clinic_run: done\n"
       << "clinic_model: " << result->sceneFile.string() << "\n"
       << "clinic_mask: " << result->maskFile.string() << "\n"
       << "clinic_case: " << result->caseFile.string() << "\n";
  std::string why;
  if (!loadScene({result->sceneFile.string()}, why)) {
    err_ << why << "\n";
    showMessage("The model could not be loaded", now);
    return;
  }
  showingSlices_ = false;
  manipulator_.home(bound_, manipulator_.aspect());
  sceneChanged();
  if (!request_.haptic.empty() && !haptic_ && !startHaptics(now))
    showMessage("Haptic device not available", now);
  else
    showMessage("The model of " + clinic_->request().out + " (b: back to the slices)", now);
}

void WindowViewer::backToSlices(double now) {
  haptic_.reset();  // zero force before the model goes
  cursor_.reset();
  renderer_->settings.indentation.depth = 0.0;
  showingSlices_ = true;
  sceneChanged();
  showMessage("Move the seeds or the window and press Enter to run again", now);
}

void WindowViewer::watchKioskModel(double now) {
  if (modelFile_.empty() || now < nextModelCheck_) return;
  nextModelCheck_ = now + kModelCheckSeconds;
  const std::int64_t stamp = modificationStamp(modelFile_);
  if (stamp == 0 || stamp == modelStamp_) return;
  modelStamp_ = stamp;
  std::string why;
  const std::string name = std::filesystem::path(modelFile_).filename().string();
  if (loadScene({modelFile_}, why)) {
    sceneChanged();
    manipulator_.home(bound_, manipulator_.aspect());
    showMessage("Showing " + name, now);
  } else {
    err_ << why << "\n";
    showMessage("Could not load " + name + "; showing the last model", now);
  }
}

void WindowViewer::setHealth(const interact::HealthKey& health, double now) {
  const sg::TissueMaterial material = sg::tissueMaterial(health.youngsModulusKPa);
  SetMaterialVisitor visitor(material);
  scene_->accept(visitor);
  if (haptic_) haptic_->setMaterial(material);
  std::string text = health.preset.empty() ? "Liver stiffness" : "Liver " + health.preset;
  if (auto preset = sg::findTissuePreset(health.preset)) text += ": " + preset->description;
  text += formatted(" (%.1f kPa)", health.youngsModulusKPa);
  showMessage(text, now);
}

void WindowViewer::showMessage(const std::string& text, double now) {
  if (kiosk_) {
    kiosk_->showMessage(text, now);
    return;
  }
  if (showingSlices_ && clinic_) {
    clinic_->view().setMessage(text);  // the seed view's own line, beside its own messages
    return;
  }
  message_ = text;
  messageUntil_ = now + 3.0;
}

void WindowViewer::drawFrame(double now) {
  redraw_ = false;
  int width = 0, height = 0;
  window().framebufferSize(width, height);
  if (width <= 0 || height <= 0) return;  // minimised
  if (showingSlices_ && overlay_) {
    drawSlices(width, height, now);
    return;
  }
  if (lastFrameStart_ >= 0.0) {
    frameMs_.push_back((now - lastFrameStart_) * 1000.0);
    if (frameMs_.size() > kFramesAveraged) frameMs_.pop_front();
  }
  lastFrameStart_ = now;

  camera_.viewMatrix = manipulator_.viewMatrix();
  camera_.fitClipPlanes(bound_);
  const glm::ivec4 viewport(0, 0, width, height);
  stereo_->render(*renderer_, displayRoot_ ? *displayRoot_ : *scene_, camera_, viewport,
                  request_.stereo);
  if (!stereoFallbackReported_ && stereo_->lastMode() != request_.stereo.mode) {
    stereoFallbackReported_ = true;
    err_ << "hes-view: this window has no quad-buffer stereo visual; drawing "
         << render::stereoModeName(stereo_->lastMode()) << " instead\n";
  }
  for (const std::string& warning : renderer_->takeWarnings())
    err_ << "hes-view: warning: " << warning << "\n";
  drawOverlay(width, height, now);
  finishFrame(width, height);
}

void WindowViewer::drawSlices(int width, int height, double now) {
  seeds::SeedPickingView& view = clinic_->view();
  const LiverJobThread& job = clinic_->job();
  if (job.running()) {
    const JobProgress progress = job.progress();
    view.setProgress(seeds::Progress{
        progress.overall(),
        job.cancelRequested() ? "Cancelling" : progress.label() + "   Esc cancels"});
  } else {
    view.setProgress(std::nullopt);
  }
  view.draw(*renderer_, *overlay_, width, height, now);
  for (const std::string& warning : renderer_->takeWarnings())
    err_ << "hes-view: warning: " << warning << "\n";
  if (help_) {
    overlay_->begin({width, height});
    const float margin = float(overlay_->pixelSize());
    const glm::vec2 size = overlay_->panelSize(seedHelpLines());
    overlay_->addPanel({float(width) - size.x - margin, margin}, seedHelpLines());
    overlay_->draw();
  }
  finishFrame(width, height);
}

void WindowViewer::finishFrame(int width, int height) {
  for (const std::string& path : pendingScreenshots_)
    takeScreenshot(path, width, height);
  pendingScreenshots_.clear();
  window().swapBuffers();
  if (quitAfterFrame_) quit_ = true;
}

void WindowViewer::drawOverlay(int width, int height, double now) {
  if (!overlay_) return;
  overlay_->begin({width, height});
  const float margin = float(overlay_->pixelSize());
  if (statistics_ == 1 && !frameMs_.empty()) {
    const double mean = std::accumulate(frameMs_.begin(), frameMs_.end(), 0.0) / frameMs_.size();
    overlay_->addPanel({margin, margin}, {formatted("%.1f fps", 1000.0 / mean)});
  } else if (statistics_ == 2) {
    const double mean =
        frameMs_.empty() ? 0.0
                         : std::accumulate(frameMs_.begin(), frameMs_.end(), 0.0) / frameMs_.size();
    std::vector<std::string> lines = render::statisticsLines(renderer_->lastFrame(), mean);
    lines.push_back("Stereo     " + std::string(render::stereoModeName(stereo_->lastMode())));
    lines.push_back(formatted("Window     %.0f", width) + formatted("x%.0f", height));
    overlay_->addPanel({margin, margin}, lines);
  }
  if (help_) {
    const glm::vec2 size = overlay_->panelSize(helpLines());
    overlay_->addPanel({float(width) - size.x - margin, margin}, helpLines());
  }
  if (haptic_ && haptic_->hasTick()) {
    const sg::haptics::TickRecord& tick = haptic_->latest();
    const glm::dvec4 clip = camera_.projectionMatrix(double(width) / height) * camera_.viewMatrix *
                            glm::dvec4(tick.proxy, 1.0);
    if (clip.w > 0.0) {
      const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
      const glm::vec2 at(float((ndc.x + 1.0) * 0.5 * width) + margin,
                         float((1.0 - ndc.y) * 0.5 * height) - margin);
      overlay_->addPanel(at, {formatted("%.2f N", tick.forceMagnitudeN)});
    }
  }
  std::string message = kiosk_ ? kiosk_->message() : message_;
  if (!kiosk_ && now > messageUntil_) message_.clear(), message.clear();
  if (!message.empty()) {
    const std::vector<std::string> lines = {message};
    const glm::vec2 size = overlay_->panelSize(lines);
    overlay_->addPanel({(float(width) - size.x) / 2.0f, float(height) - size.y - 2.0f * margin},
                       lines);
  }
  overlay_->draw();
}

bool WindowViewer::startHaptics(double now) {
  std::ostringstream why;
  haptic_ = HapticSession::open(registry_, request_.haptic, *scene_, why);
  if (!haptic_) {
    err_ << why.str();
    if (!kiosk_) return false;
    // A kiosk runs on without its device and says so.
    showMessage("Haptic device not available", now);
    return true;
  }
  cursor_ = std::make_unique<HapticCursor>(haptic_->tipRadius(), 10.0 * haptic_->tipRadius());
  // The simulated tip starts under the middle of the window, in front of the model.
  int w = 0, h = 0;
  window().windowSize(w, h);
  cursorPosition_ = glm::dvec2(w, h) * 0.5;
  camera_.viewMatrix = manipulator_.viewMatrix();
  placeSimulatedTip();
  if (!haptic_->start(why)) {
    err_ << why.str();
    haptic_.reset();
    cursor_.reset();
    if (!kiosk_) return false;
    showMessage("Haptic device not available", now);
    return true;
  }
  out_ << "haptics: " << haptic_->uri() << ", " << haptic_->schedulingReport() << "\n";
  return true;
}

void WindowViewer::placeSimulatedTip() {
  if (!haptic_->simulated()) return;
  int w = 0, h = 0;
  window().windowSize(w, h);
  // On the plane facing the camera at the front of the model's bounding sphere, so that the tip
  // starts outside the organ and the wheel pushes it in.
  const glm::dvec3 center = bound_.valid() ? bound_.center() : glm::dvec3(0.0);
  const double radius = bound_.valid() ? bound_.radius() : 1.0;
  const glm::dvec3 toward = glm::normalize(center - camera_.eye());
  haptic_->moveSimulatedTip(camera_, cursorPosition_, {w, h}, center - toward * radius);
}

void WindowViewer::sceneChanged() {
  if (request_.stiffnessKPa) {
    SetMaterialVisitor visitor(sg::tissueMaterial(*request_.stiffnessKPa));
    scene_->accept(visitor);
  }
  displayRoot_ = sg::Group::create();
  displayRoot_->addChild(scene_);
  if (cursor_) displayRoot_->addChild(sg::ref_ptr<sg::Node>(&cursor_->node()));
  if (haptic_) haptic_->setScene(*scene_);
}

void WindowViewer::updateHaptics(double now) {
  if (!haptic_) return;
  placeSimulatedTip();
  haptic_->update();
  if (!haptic_->connected() && !hapticLostReported_) {
    hapticLostReported_ = true;
    err_ << "hes-view: the haptic device " << haptic_->uri() << " was lost\n";
    showMessage("Haptic device unplugged", now);
  }
  render::Indentation& dent = renderer_->settings.indentation;
  dent.depth = 0.0;
  if (!haptic_->hasTick()) return;
  const sg::haptics::TickRecord& tick = haptic_->latest();
  cursor_->update(tick.proxy, tick.forceN, tick.contact);
  const glm::dvec3 into = tick.tip - tick.proxy;
  const double depth = glm::length(into);
  if (tick.contact && depth > 0.0) {
    dent.center = tick.proxy;
    dent.direction = into / depth;
    // Drawn no deeper than the tip is wide: past that the half-space picture no longer holds.
    dent.depth = std::min(depth, 2.0 * haptic_->tipRadius());
    dent.tipRadius = haptic_->tipRadius();
  }
}

void WindowViewer::takeScreenshot(const std::string& path, int width, int height) {
  sg::ref_ptr<sg::Image> image = render::captureBackBuffer(width, height);
  sg::WriteResult written = registry_.writeImage(*image, path);
  if (!written.ok()) {
    err_ << "hes-view: " << written.message() << "\n";
    return;
  }
  out_ << "screenshot: " << path << "\n";
}

}  // namespace hes
