#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "interact/InputEvent.h"

struct GLFWwindow;

namespace hes {

struct WindowOptions {
  int width = 1280;
  int height = 720;
  std::string title = "hes-view";
  // -1: a window on the desktop; otherwise fullscreen on that monitor (0 the primary one).
  int fullscreenMonitor = -1;
  bool decorated = true;
  bool cursorHidden = false;
  bool quadBufferStereo = false;  // asks for a stereo visual; create() fails where none exists
  int samples = 4;                // multisampling of the default framebuffer, 0 for none
  bool vsync = true;
};

// A GLFW window with an OpenGL 3.3 core context, its input turned into interact::InputEvents
// (time from glfwGetTime) and typed characters. One per process: GLFW is initialised with the
// first and terminated with the last.
class GlfwWindow {
 public:
  static std::variant<std::unique_ptr<GlfwWindow>, std::string> create(
      const WindowOptions& options);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  // The monitors' names, the primary one first (empty before the first window or without any).
  static std::vector<std::string> monitorNames();

  bool shouldClose() const;
  void requestClose();
  void swapBuffers();
  // Waits for input at most `seconds` (0: only what is queued), then returns what came.
  std::vector<interact::InputEvent> pollEvents(double seconds);
  std::vector<unsigned> takeCharacters();

  double time() const;
  // The framebuffer's size in pixels (what GL draws into) and the window's in screen
  // coordinates (what cursor positions are in); they differ on scaled displays.
  void framebufferSize(int& width, int& height) const;
  void windowSize(int& width, int& height) const;

  bool fullscreen() const;
  // Fullscreen on `monitor` (clamped to those present) or back to the last windowed place.
  void setFullscreen(bool on, int monitor = 0);
  void setCursorHidden(bool hidden);
  void setTitle(const std::string& title);
  bool hasQuadBufferStereo() const { return stereo_; }

 private:
  GlfwWindow() = default;
  static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void onChar(GLFWwindow* w, unsigned codepoint);
  static void onButton(GLFWwindow* w, int button, int action, int mods);
  static void onMove(GLFWwindow* w, double x, double y);
  static void onScroll(GLFWwindow* w, double dx, double dy);
  static void onResize(GLFWwindow* w, int width, int height);

  GLFWwindow* window_ = nullptr;
  bool stereo_ = false;
  double cursorX_ = 0.0, cursorY_ = 0.0;
  int windowedX_ = 100, windowedY_ = 100, windowedW_ = 1280, windowedH_ = 720;
  std::vector<interact::InputEvent> events_;
  std::vector<unsigned> characters_;
};

}  // namespace hes
