#include "interact/KioskController.h"

#include <algorithm>
#include <glm/glm.hpp>
#include <utility>

namespace hes::interact {

KioskController::KioskController(KioskConfig config, TrackballManipulator& manipulator, double now)
    : config_(std::move(config)), manipulator_(manipulator), lastInput_(now), turnedUntil_(now) {}

bool KioskController::isBlockedViewerKey(int keyCode) {
  return keyCode == key::Escape || keyCode == key::Q || keyCode == key::F;
}

bool KioskController::chordHeld(int mods) const {
  return std::all_of(config_.exitChord.begin(), config_.exitChord.end(), [&](const NamedKey& k) {
    // A modifier may also be known only from the event's bits (pressed before the window had
    // focus); other keys must have been seen going down.
    if (k.isModifier() && (mods & k.modifierBit)) return true;
    return std::any_of(k.codes.begin(), k.codes.end(), [&](int c) { return held_.count(c) > 0; });
  });
}

bool KioskController::inChord(int keyCode) const {
  return std::any_of(config_.exitChord.begin(), config_.exitChord.end(), [&](const NamedKey& k) {
    return std::find(k.codes.begin(), k.codes.end(), keyCode) != k.codes.end();
  });
}

const HealthKey* KioskController::healthKeyFor(int keyCode) const {
  for (const auto& health : config_.healthKeys) {
    if (std::find(health.key.codes.begin(), health.key.codes.end(), keyCode) !=
        health.key.codes.end())
      return &health;
  }
  return nullptr;
}

KioskAction KioskController::handle(const InputEvent& event) {
  using Type = InputEvent::Type;
  if (event.isUserInput()) {
    lastInput_ = std::max(lastInput_, event.time);
    turnedUntil_ = lastInput_;
    homedThisIdle_ = false;
    turning_ = false;
    if (homing_) manipulator_.stop();  // someone is here: the glide home gives way
    homing_ = false;
  }
  if (!event.isKey()) return {};
  if (event.type == Type::KeyRelease) held_.erase(event.key);
  if (event.type == Type::KeyPress) held_.insert(event.key);

  const bool chordKey = inChord(event.key);
  if (event.type == Type::KeyPress && chordKey && chordHeld(event.mods))
    return {KioskAction::Type::Exit, std::nullopt};
  if (const HealthKey* health = healthKeyFor(event.key)) {
    if (event.type == Type::KeyPress) return {KioskAction::Type::SetHealth, *health};
    return {KioskAction::Type::Swallow, std::nullopt};
  }
  if (chordKey || isBlockedViewerKey(event.key)) return {KioskAction::Type::Swallow, std::nullopt};
  return {};
}

void KioskController::update(double now) {
  const double idle = now - lastInput_;
  if (config_.homeAfterS && !homedThisIdle_ && idle >= *config_.homeAfterS) {
    homedThisIdle_ = true;
    homing_ = true;
    const double start = lastInput_ + *config_.homeAfterS;
    homeArrival_ = start + config_.homeAnimationS;
    manipulator_.animateHome(config_.homeAnimationS, start);
  }
  manipulator_.update(now);
  if (homing_ && !manipulator_.animating()) homing_ = false;

  turning_ = false;
  if (config_.idleRotateAfterS && !homing_ && config_.rotateDegreesPerS != 0.0) {
    const double rotateStart = lastInput_ + *config_.idleRotateAfterS;
    // Integrate from the threshold (or the arrival home), not from the last frame, so that the
    // angle turned does not depend on the frame rate.
    double from = std::max(turnedUntil_, rotateStart);
    if (homedThisIdle_) from = std::max(from, homeArrival_);
    if (now >= rotateStart) turning_ = true;
    if (now > from) {
      manipulator_.rotateAboutUp(glm::radians(config_.rotateDegreesPerS) * (now - from));
      turnedUntil_ = now;
    }
  } else {
    turnedUntil_ = std::max(turnedUntil_, now);
  }

  if (!message_.empty() && now >= messageUntil_) message_.clear();
}

void KioskController::showMessage(std::string text, double now) {
  message_ = std::move(text);
  messageUntil_ = now + config_.messageSeconds;
}

}  // namespace hes::interact
