#pragma once

#include <optional>
#include <set>
#include <string>

#include "interact/InputEvent.h"
#include "interact/KioskConfig.h"
#include "interact/TrackballManipulator.h"

namespace hes::interact {

// What the window does with an event in kiosk mode.
struct KioskAction {
  enum class Type {
    PassThrough,  // handle the event as hes-view normally does (manipulator, viewer keys)
    Swallow,      // drop it: a key that would leave or change the kiosk's window, or a kiosk key
    Exit,         // the exit chord is complete: close the window
    SetHealth,    // apply `health` to the model's haptic nodes
  };
  Type type = Type::PassThrough;
  std::optional<HealthKey> health;
};

// How the kiosk's window must look.
struct KioskWindow {
  int monitor = 0;
  bool fullscreen = true;
  bool cursorHidden = true;
  bool decorated = false;
};

// Kiosk mode's behaviour over InputEvents and time: it turns the model slowly after a while
// with no input, glides home after a longer while, leaves only by the exit chord, maps health
// keys and keeps a message on screen for a while. The window owns the manipulator and gives it
// the events this passes through.
class KioskController {
 public:
  KioskController(KioskConfig config, TrackballManipulator& manipulator, double now);

  KioskAction handle(const InputEvent& event);
  // Call once a frame, after the manipulator has had the frame's events: it turns the model or
  // sends it home as the idle time says, and updates the manipulator's throw and animation.
  void update(double now);

  // Shows `text` (e.g. "haptic device unplugged") for the configured message_seconds.
  void showMessage(std::string text, double now);
  // The message on screen as of the last update (empty when none).
  const std::string& message() const { return message_; }

  KioskWindow window() const { return {config_.monitor, true, true, false}; }
  const KioskConfig& config() const { return config_; }
  double lastInputTime() const { return lastInput_; }
  bool turning() const { return turning_; }
  bool returningHome() const { return homing_; }
  // The keys of the normal viewer that kiosk mode drops: Escape and q (quit), f (fullscreen).
  static bool isBlockedViewerKey(int keyCode);

 private:
  bool chordHeld(int mods) const;
  bool inChord(int keyCode) const;
  const HealthKey* healthKeyFor(int keyCode) const;

  KioskConfig config_;
  TrackballManipulator& manipulator_;
  double lastInput_;
  double turnedUntil_;  // the time up to which idle turning has been applied
  bool homedThisIdle_ = false;
  double homeArrival_ = 0.0;  // when the idle home animation ends
  bool homing_ = false;
  bool turning_ = false;
  std::set<int> held_;
  std::string message_;
  double messageUntil_ = 0.0;
};

}  // namespace hes::interact
