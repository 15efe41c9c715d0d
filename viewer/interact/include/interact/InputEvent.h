#pragma once

namespace hes::interact {

// GLFW_MOUSE_BUTTON_LEFT/RIGHT/MIDDLE.
enum class MouseButton { Left = 0, Right = 1, Middle = 2 };

// One window event, independent of the window system. Positions are window pixels with y down
// (GLFW's cursor convention); time is seconds on a steady clock the caller supplies, so tests
// control it.
struct InputEvent {
  enum class Type {
    KeyPress,
    KeyRelease,
    KeyRepeat,
    ButtonPress,
    ButtonRelease,
    MouseMove,
    Scroll,
    Resize
  };

  Type type = Type::MouseMove;
  double time = 0.0;
  int key = -1;  // key code (interact::key, = GLFW_KEY_*) for key events
  int mods = 0;  // interact::mod bits (= GLFW_MOD_*) where the window knows them
  MouseButton button = MouseButton::Left;
  double x = 0.0;  // cursor for button and move events
  double y = 0.0;
  double scrollX = 0.0;  // scroll offsets; positive y is GLFW's "scroll up"
  double scrollY = 0.0;
  int width = 0;  // framebuffer size for resize events
  int height = 0;

  bool isKey() const {
    return type == Type::KeyPress || type == Type::KeyRelease || type == Type::KeyRepeat;
  }
  // Everything but a resize is someone touching the installation.
  bool isUserInput() const { return type != Type::Resize; }

  static InputEvent keyPress(int keyCode, double t, int modifiers = 0) {
    return keyEvent(Type::KeyPress, keyCode, t, modifiers);
  }
  static InputEvent keyRelease(int keyCode, double t, int modifiers = 0) {
    return keyEvent(Type::KeyRelease, keyCode, t, modifiers);
  }
  static InputEvent keyRepeat(int keyCode, double t, int modifiers = 0) {
    return keyEvent(Type::KeyRepeat, keyCode, t, modifiers);
  }
  static InputEvent buttonPress(MouseButton b, double px, double py, double t, int modifiers = 0) {
    return buttonEvent(Type::ButtonPress, b, px, py, t, modifiers);
  }
  static InputEvent buttonRelease(MouseButton b, double px, double py, double t,
                                  int modifiers = 0) {
    return buttonEvent(Type::ButtonRelease, b, px, py, t, modifiers);
  }
  static InputEvent mouseMove(double px, double py, double t, int modifiers = 0) {
    InputEvent e;
    e.type = Type::MouseMove;
    e.x = px;
    e.y = py;
    e.time = t;
    e.mods = modifiers;
    return e;
  }
  static InputEvent scroll(double dx, double dy, double t) {
    InputEvent e;
    e.type = Type::Scroll;
    e.scrollX = dx;
    e.scrollY = dy;
    e.time = t;
    return e;
  }
  static InputEvent resize(int w, int h, double t) {
    InputEvent e;
    e.type = Type::Resize;
    e.width = w;
    e.height = h;
    e.time = t;
    return e;
  }

 private:
  static InputEvent keyEvent(Type type, int keyCode, double t, int modifiers) {
    InputEvent e;
    e.type = type;
    e.key = keyCode;
    e.time = t;
    e.mods = modifiers;
    return e;
  }
  static InputEvent buttonEvent(Type type, MouseButton b, double px, double py, double t,
                                int modifiers) {
    InputEvent e;
    e.type = type;
    e.button = b;
    e.x = px;
    e.y = py;
    e.time = t;
    e.mods = modifiers;
    return e;
  }
};

}  // namespace hes::interact
