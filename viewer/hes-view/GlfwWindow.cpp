#include "GlfwWindow.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <mutex>

namespace hes {
namespace {

// GLFW reports errors through one global callback; the last one explains a failed call.
std::string& lastError() {
  static std::string error;
  return error;
}
int& openWindows() {
  static int count = 0;
  return count;
}

void recordError(int code, const char* description) {
  char hex[16];
  std::snprintf(hex, sizeof(hex), "0x%05x", unsigned(code));
  lastError() =
      std::string(description ? description : "unknown error") + " (GLFW error " + hex + ")";
}

bool initialise(std::string& why) {
  if (openWindows() > 0) return true;
  glfwSetErrorCallback(recordError);
  if (!glfwInit()) {
    const char* display = std::getenv("DISPLAY");
    why = "no window system: " + lastError() +
          (display == nullptr || *display == '\0' ? " (DISPLAY is not set)" : "") +
          "; without a display, render with --offscreen WxH, or run under xvfb-run";
    return false;
  }
  return true;
}

GLFWmonitor* monitorAt(int index) {
  int count = 0;
  GLFWmonitor** monitors = glfwGetMonitors(&count);
  if (count == 0) return nullptr;
  // glfwGetMonitors lists the primary monitor first.
  return monitors[std::clamp(index, 0, count - 1)];
}

GlfwWindow* self(GLFWwindow* w) {
  return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
}

}  // namespace

std::variant<std::unique_ptr<GlfwWindow>, std::string> GlfwWindow::create(
    const WindowOptions& options) {
  std::string why;
  if (!initialise(why)) return why;
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, options.samples);
  glfwWindowHint(GLFW_DECORATED, options.decorated ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_STEREO, options.quadBufferStereo ? GLFW_TRUE : GLFW_FALSE);

  std::unique_ptr<GlfwWindow> out(new GlfwWindow());
  GLFWmonitor* monitor = nullptr;
  int width = options.width, height = options.height;
  if (options.fullscreenMonitor >= 0) {
    monitor = monitorAt(options.fullscreenMonitor);
    if (monitor) {
      const GLFWvidmode* mode = glfwGetVideoMode(monitor);
      width = mode->width;
      height = mode->height;
      glfwWindowHint(GLFW_REFRESH_RATE, mode->refreshRate);
    }
  }
  out->windowedW_ = options.width;
  out->windowedH_ = options.height;
  lastError().clear();
  out->window_ = glfwCreateWindow(width, height, options.title.c_str(), monitor, nullptr);
  if (!out->window_) {
    if (openWindows() == 0) glfwTerminate();
    return (options.quadBufferStereo ? "no quad-buffer stereo window: " : "no window: ") +
           lastError();
  }
  ++openWindows();
  out->stereo_ = options.quadBufferStereo;
  glfwSetWindowUserPointer(out->window_, out.get());
  glfwMakeContextCurrent(out->window_);
  glfwSwapInterval(options.vsync ? 1 : 0);
  glfwSetKeyCallback(out->window_, onKey);
  glfwSetCharCallback(out->window_, onChar);
  glfwSetMouseButtonCallback(out->window_, onButton);
  glfwSetCursorPosCallback(out->window_, onMove);
  glfwSetScrollCallback(out->window_, onScroll);
  glfwSetFramebufferSizeCallback(out->window_, onResize);
  out->setCursorHidden(options.cursorHidden);
  return out;
}

GlfwWindow::~GlfwWindow() {
  if (!window_) return;
  glfwDestroyWindow(window_);
  if (--openWindows() == 0) glfwTerminate();
}

std::vector<std::string> GlfwWindow::monitorNames() {
  std::vector<std::string> names;
  if (openWindows() == 0) return names;
  int count = 0;
  GLFWmonitor** monitors = glfwGetMonitors(&count);
  for (int i = 0; i < count; ++i) {
    const char* name = glfwGetMonitorName(monitors[i]);
    names.emplace_back(name ? name : "monitor " + std::to_string(i));
  }
  return names;
}

bool GlfwWindow::shouldClose() const {
  return glfwWindowShouldClose(window_);
}
void GlfwWindow::requestClose() {
  glfwSetWindowShouldClose(window_, GLFW_TRUE);
}
void GlfwWindow::swapBuffers() {
  glfwSwapBuffers(window_);
}
double GlfwWindow::time() const {
  return glfwGetTime();
}

std::vector<interact::InputEvent> GlfwWindow::pollEvents(double seconds) {
  if (seconds > 0.0)
    glfwWaitEventsTimeout(seconds);
  else
    glfwPollEvents();
  std::vector<interact::InputEvent> out;
  out.swap(events_);
  return out;
}

std::vector<unsigned> GlfwWindow::takeCharacters() {
  std::vector<unsigned> out;
  out.swap(characters_);
  return out;
}

void GlfwWindow::framebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}
void GlfwWindow::windowSize(int& width, int& height) const {
  glfwGetWindowSize(window_, &width, &height);
}

bool GlfwWindow::fullscreen() const {
  return glfwGetWindowMonitor(window_) != nullptr;
}

void GlfwWindow::setFullscreen(bool on, int monitorIndex) {
  if (on == fullscreen()) return;
  if (on) {
    GLFWmonitor* monitor = monitorAt(monitorIndex);
    if (!monitor) return;
    glfwGetWindowPos(window_, &windowedX_, &windowedY_);
    glfwGetWindowSize(window_, &windowedW_, &windowedH_);
    const GLFWvidmode* mode = glfwGetVideoMode(monitor);
    glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
  } else {
    glfwSetWindowMonitor(window_, nullptr, windowedX_, windowedY_, windowedW_, windowedH_,
                         GLFW_DONT_CARE);
  }
}

void GlfwWindow::setCursorHidden(bool hidden) {
  glfwSetInputMode(window_, GLFW_CURSOR, hidden ? GLFW_CURSOR_HIDDEN : GLFW_CURSOR_NORMAL);
}

void GlfwWindow::setTitle(const std::string& title) {
  glfwSetWindowTitle(window_, title.c_str());
}

void GlfwWindow::onKey(GLFWwindow* w, int key, int, int action, int mods) {
  GlfwWindow* me = self(w);
  const double t = glfwGetTime();
  if (action == GLFW_PRESS)
    me->events_.push_back(interact::InputEvent::keyPress(key, t, mods));
  else if (action == GLFW_RELEASE)
    me->events_.push_back(interact::InputEvent::keyRelease(key, t, mods));
  else
    me->events_.push_back(interact::InputEvent::keyRepeat(key, t, mods));
}

void GlfwWindow::onChar(GLFWwindow* w, unsigned codepoint) {
  self(w)->characters_.push_back(codepoint);
}

namespace {
bool toButton(int glfwButton, interact::MouseButton& out) {
  switch (glfwButton) {
    case GLFW_MOUSE_BUTTON_LEFT:
      out = interact::MouseButton::Left;
      return true;
    case GLFW_MOUSE_BUTTON_RIGHT:
      out = interact::MouseButton::Right;
      return true;
    case GLFW_MOUSE_BUTTON_MIDDLE:
      out = interact::MouseButton::Middle;
      return true;
    default:
      return false;
  }
}
}  // namespace

void GlfwWindow::onButton(GLFWwindow* w, int button, int action, int mods) {
  GlfwWindow* me = self(w);
  interact::MouseButton which;
  if (!toButton(button, which)) return;
  const double t = glfwGetTime();
  me->events_.push_back(
      action == GLFW_PRESS
          ? interact::InputEvent::buttonPress(which, me->cursorX_, me->cursorY_, t, mods)
          : interact::InputEvent::buttonRelease(which, me->cursorX_, me->cursorY_, t, mods));
}

void GlfwWindow::onMove(GLFWwindow* w, double x, double y) {
  GlfwWindow* me = self(w);
  me->cursorX_ = x;
  me->cursorY_ = y;
  me->events_.push_back(interact::InputEvent::mouseMove(x, y, glfwGetTime()));
}

void GlfwWindow::onScroll(GLFWwindow* w, double dx, double dy) {
  self(w)->events_.push_back(interact::InputEvent::scroll(dx, dy, glfwGetTime()));
}

void GlfwWindow::onResize(GLFWwindow* w, int width, int height) {
  self(w)->events_.push_back(interact::InputEvent::resize(width, height, glfwGetTime()));
}

}  // namespace hes
