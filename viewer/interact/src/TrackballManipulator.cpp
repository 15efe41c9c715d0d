#include "interact/TrackballManipulator.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "interact/Keys.h"

namespace hes::interact {
namespace {

// A release later than this after the last motion means the mouse had stopped (osg's 0.02 s).
constexpr double kThrowReleaseWindow = 0.02;
// Slower than this (normalised window units per second) is not a throw (osg's velocity 0.1).
constexpr double kThrowMinimumSpeed = 0.1;

int buttonBit(MouseButton b) {
  return 1 << int(b);
}

// osg's projection onto the virtual trackball: a sphere of radius r near the middle, a
// hyperbolic sheet beyond r/sqrt(2) so that the cursor never falls off the ball.
double projectToSphere(double r, double x, double y) {
  const double d = std::sqrt(x * x + y * y);
  if (d < r * std::sqrt(0.5)) return std::sqrt(r * r - d * d);
  const double t = r * std::sqrt(0.5);
  return t * t / d;
}

glm::dquat orientationLookingAt(const glm::dvec3& eye, const glm::dvec3& center,
                                const glm::dvec3& upDirection) {
  const glm::dvec3 back = glm::normalize(eye - center);
  const glm::dvec3 right = glm::normalize(glm::cross(upDirection, back));
  const glm::dvec3 cameraUp = glm::cross(back, right);
  return glm::normalize(glm::quat_cast(glm::dmat3(right, cameraUp, back)));
}

}  // namespace

void TrackballManipulator::setPose(const Pose& pose) {
  pose_ = pose;
  pose_.rotation = glm::normalize(pose_.rotation);
  stop();
}

void TrackballManipulator::setLookAt(const glm::dvec3& eyePosition, const glm::dvec3& center,
                                     const glm::dvec3& upDirection) {
  Pose pose;
  pose.center = center;
  pose.distance = std::max(glm::length(eyePosition - center), 1e-12);
  pose.rotation = orientationLookingAt(eyePosition, center, upDirection);
  setPose(pose);
}

glm::dmat4 TrackballManipulator::viewMatrix() const {
  const glm::dmat4 toCamera = glm::mat4_cast(glm::conjugate(pose_.rotation));
  return glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, -pose_.distance)) * toCamera *
         glm::translate(glm::dmat4(1.0), -pose_.center);
}

glm::dvec3 TrackballManipulator::eye() const {
  return pose_.center + pose_.rotation * glm::dvec3(0.0, 0.0, pose_.distance);
}

void TrackballManipulator::setViewport(int width, int height) {
  width_ = std::max(width, 1);
  height_ = std::max(height, 1);
  homeAspect_ = aspect();
}

void TrackballManipulator::home(const sg::BoundingBox& bound, double aspectRatio) {
  bound_ = bound;
  if (aspectRatio > 0.0 && std::isfinite(aspectRatio)) homeAspect_ = aspectRatio;
  home();
}

void TrackballManipulator::home() {
  stop();
  pose_ = homePose();
}

TrackballManipulator::Pose TrackballManipulator::homePose() const {
  // The same arithmetic as render::ViewCamera::home, so that the two views are the same.
  const glm::dvec3 center = bound_.valid() ? bound_.center() : glm::dvec3(0.0);
  const double radius = bound_.valid() && bound_.radius() > 0.0 ? bound_.radius() : 1.0;
  const double halfV = glm::radians(fovyDegrees) * 0.5;
  const double halfH = std::atan(std::tan(halfV) * homeAspect_);
  Pose pose;
  pose.center = center;
  pose.distance = radius / std::sin(std::min(halfV, halfH));
  pose.rotation = orientationLookingAt(center + glm::dvec3(0.0, -pose.distance, 0.0), center,
                                       glm::dvec3(0.0, 0.0, 1.0));
  return pose;
}

void TrackballManipulator::animateHome(double seconds, double now) {
  stop();
  if (!(seconds > 0.0) || !std::isfinite(seconds)) {
    home();
    return;
  }
  animating_ = true;
  animationFrom_ = pose_;
  animationStart_ = now;
  animationSeconds_ = seconds;
}

void TrackballManipulator::rotateAboutUp(double radians) {
  if (glm::length(up) <= 0.0) return;
  pose_.rotation = glm::normalize(glm::angleAxis(-radians, glm::normalize(up)) * pose_.rotation);
}

void TrackballManipulator::stop() {
  thrown_ = false;
  animating_ = false;
}

glm::dvec2 TrackballManipulator::normalised(double x, double y) const {
  return {2.0 * x / double(width_) - 1.0, 1.0 - 2.0 * y / double(height_)};
}

double TrackballManipulator::minimumDistance() const {
  const double radius = bound_.valid() && bound_.radius() > 0.0 ? bound_.radius() : 1.0;
  return std::max(minimumDistanceRatio * radius, 1e-12);
}

bool TrackballManipulator::handle(const InputEvent& event) {
  using Type = InputEvent::Type;
  switch (event.type) {
    case Type::Resize:
      if (event.width > 0 && event.height > 0) setViewport(event.width, event.height);
      return false;
    case Type::KeyPress:
    case Type::KeyRelease:
    case Type::KeyRepeat: {
      const int bit = modifierBitOfKey(event.key);
      if (event.type == Type::KeyPress) mods_ = event.mods | bit;
      if (event.type == Type::KeyRelease) mods_ = event.mods & ~bit;
      if (event.type == Type::KeyPress && event.key == key::Space) {
        home();
        return true;
      }
      return false;
    }
    case Type::ButtonPress:
      stop();
      buttons_ |= buttonBit(event.button);
      mods_ = event.mods;
      last_ = normalised(event.x, event.y);
      lastTime_ = event.time;
      lastMotionRotated_ = false;
      return true;
    case Type::ButtonRelease:
      if ((buttons_ & buttonBit(event.button)) == 0) return false;
      release(event);
      return true;
    case Type::MouseMove:
      if (buttons_ == 0) {
        last_ = normalised(event.x, event.y);
        lastTime_ = event.time;
        return false;
      }
      drag(event);
      return true;
    case Type::Scroll:
      if (event.scrollY == 0.0) return false;
      animating_ = false;
      zoom(wheelZoomFactor * event.scrollY);
      return true;
  }
  return false;
}

void TrackballManipulator::drag(const InputEvent& event) {
  const glm::dvec2 to = normalised(event.x, event.y);
  const glm::dvec2 from = last_;
  const double dt = event.time - lastTime_;
  const int mods = mods_ | event.mods;
  const bool left = buttons_ & buttonBit(MouseButton::Left);
  const bool middle = buttons_ & buttonBit(MouseButton::Middle);
  const bool right = buttons_ & buttonBit(MouseButton::Right);
  lastMotionRotated_ = false;
  if (middle || (left && right) || (right && (mods & mod::Control)) ||
      (left && (mods & (mod::Control | mod::Shift)))) {
    pan(from, to);
  } else if (left) {
    const glm::dquat before = pose_.rotation;
    rotateTrackball(from, to);
    // The camera's turn in world space since the last motion, as an angular velocity.
    const glm::dquat turn = pose_.rotation * glm::conjugate(before);
    const double angle = glm::angle(turn);
    const glm::dvec3 axis = glm::axis(turn);
    const double moved = glm::length(to - from);
    lastMotionRotated_ = dt > 0.0 && angle > 0.0 && moved > dt * kThrowMinimumSpeed;
    if (lastMotionRotated_) spin_ = axis * (angle / dt);
  } else if (right) {
    zoom(to.y - from.y);
  }
  last_ = to;
  lastTime_ = event.time;
}

void TrackballManipulator::release(const InputEvent& event) {
  buttons_ &= ~buttonBit(event.button);
  if (buttons_ != 0) return;
  const bool stillMoving = event.time - lastTime_ <= kThrowReleaseWindow;
  if (allowThrow && lastMotionRotated_ && stillMoving) {
    thrown_ = true;
    throwTime_ = event.time;
  }
  lastMotionRotated_ = false;
}

void TrackballManipulator::rotateTrackball(const glm::dvec2& from, const glm::dvec2& to) {
  // osg's OrbitManipulator::trackball: both cursor points on the ball in world space; the
  // camera turns about to x from by asin(|to - from| / 2r), so the model follows the cursor.
  const glm::dquat& q = pose_.rotation;
  const glm::dvec3 side = q * glm::dvec3(1.0, 0.0, 0.0);
  const glm::dvec3 upward = q * glm::dvec3(0.0, 1.0, 0.0);
  const glm::dvec3 back = q * glm::dvec3(0.0, 0.0, 1.0);
  const double r = trackballSize;
  const glm::dvec3 p1 = side * from.x + upward * from.y + back * projectToSphere(r, from.x, from.y);
  const glm::dvec3 p2 = side * to.x + upward * to.y + back * projectToSphere(r, to.x, to.y);
  const glm::dvec3 axis = glm::cross(p2, p1);
  const double length = glm::length(axis);
  if (!(length > 0.0)) return;
  const double t = std::clamp(glm::length(p2 - p1) / (2.0 * r), -1.0, 1.0);
  const double angle = std::asin(t);
  pose_.rotation = glm::normalize(glm::angleAxis(angle, axis / length) * q);
}

void TrackballManipulator::pan(const glm::dvec2& from, const glm::dvec2& to) {
  // The world size of one normalised unit at the centre's depth, so that the model stays under
  // the cursor.
  const double halfHeight = pose_.distance * std::tan(glm::radians(fovyDegrees) * 0.5);
  const glm::dvec2 delta = to - from;
  const glm::dvec3 shift(delta.x * halfHeight * aspect(), delta.y * halfHeight, 0.0);
  pose_.center -= pose_.rotation * shift;
}

void TrackballManipulator::zoom(double dy) {
  // Multiplicative as osg's zoomModel; the floor keeps the camera from reaching the centre.
  const double scale = 1.0 + dy;
  const double floor = minimumDistance();
  if (!(scale > 0.0)) {
    pose_.distance = std::min(pose_.distance, floor);
    return;
  }
  const double next = pose_.distance * scale;
  pose_.distance = next < floor ? std::min(pose_.distance, floor) : next;
}

void TrackballManipulator::update(double now) {
  if (animating_) {
    const double s = (now - animationStart_) / animationSeconds_;
    if (s >= 1.0) {
      animating_ = false;
      pose_ = homePose();
    } else if (s > 0.0) {
      const double e = s * s * (3.0 - 2.0 * s);  // smoothstep: starts and stops gently
      const Pose target = homePose();
      pose_.center = glm::mix(animationFrom_.center, target.center, e);
      pose_.distance =
          animationFrom_.distance * std::pow(target.distance / animationFrom_.distance, e);
      pose_.rotation = glm::normalize(glm::slerp(animationFrom_.rotation, target.rotation, e));
    }
  }
  if (thrown_) {
    const double dt = now - throwTime_;
    const double rate = glm::length(spin_);
    if (dt > 0.0 && rate > 0.0) {
      pose_.rotation = glm::normalize(glm::angleAxis(rate * dt, spin_ / rate) * pose_.rotation);
      throwTime_ = now;
    }
  }
}

}  // namespace hes::interact
