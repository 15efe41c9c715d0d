#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "interact/InputEvent.h"
#include "sg/math/BoundingBox.h"

namespace hes::interact {

// osgGA::TrackballManipulator's behaviour over InputEvents: the camera orbits a centre at a
// distance with an orientation quaternion.
//   left drag              rotate (osg's virtual trackball: a sphere of radius trackballSize in
//                          normalised window coordinates, flattened to a hyperbola outside)
//   middle drag, left+right, ctrl+right, ctrl+left or shift+left drag
//                          pan: the point under the cursor at the centre's depth follows it
//   right drag             zoom: distance *= 1 + dy (dy in normalised height, up is positive)
//   scroll                 zoom: distance *= 1 + wheelZoomFactor per step (osg: up moves away)
//   space                  home
// Releasing a rotating drag while the mouse still moves keeps it spinning (throw) until the next
// press, home or stop(). The view matrix goes to render::ViewCamera::viewMatrix.
class TrackballManipulator {
 public:
  struct Pose {
    glm::dvec3 center{0.0};
    double distance = 1.0;
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // camera to world orientation
    bool operator==(const Pose&) const = default;
  };

  // Settings, osg's defaults.
  bool allowThrow = true;
  double trackballSize = 0.8;
  double wheelZoomFactor = 0.1;
  double minimumDistanceRatio = 0.05;  // of the bound's radius: zoom stops there
  double fovyDegrees = 30.0;           // must match the camera's for home and pan
  glm::dvec3 up{0.0, 0.0, 1.0};        // the axis rotateAboutUp turns about

  const Pose& pose() const { return pose_; }
  void setPose(const Pose& pose);
  glm::dvec3 center() const { return pose_.center; }
  double distance() const { return pose_.distance; }
  glm::dquat rotation() const { return pose_.rotation; }
  // Looks from `eye` at `center` with `upDirection` roughly up.
  void setLookAt(const glm::dvec3& eye, const glm::dvec3& center, const glm::dvec3& upDirection);

  glm::dmat4 viewMatrix() const;
  glm::dvec3 eye() const;

  // The window's size in pixels (resize events set it too); mouse motion is normalised by it,
  // and home uses its aspect from then on.
  void setViewport(int width, int height);
  double aspect() const { return double(width_) / double(height_); }

  // Remembers the bound and aspect, and goes to osgviewer's home view of it: the same view as
  // render::ViewCamera::home (looking along +y at the sphere's centre, +z up, from the distance
  // where the sphere fits the narrower field of view).
  void home(const sg::BoundingBox& bound, double aspect);
  // Home of the last bound at the current aspect.
  void home();
  Pose homePose() const;
  // Glides from the current pose to home over `seconds` (eased; ends exactly at home).
  void animateHome(double seconds, double now);
  bool animating() const { return animating_; }

  // Turns the model by `radians` about the world up axis through the centre (right-handed:
  // positive is counter-clockwise seen from above); the camera orbits the other way.
  void rotateAboutUp(double radians);

  // Returns true where the event moved the camera or was used (a button or the home key).
  bool handle(const InputEvent& event);
  // Advances a throw and a home animation to `now`.
  void update(double now);
  bool thrown() const { return thrown_; }
  // Stops a throw and a home animation.
  void stop();

 private:
  glm::dvec2 normalised(double x, double y) const;
  void rotateTrackball(const glm::dvec2& from, const glm::dvec2& to);
  void pan(const glm::dvec2& from, const glm::dvec2& to);
  void zoom(double dy);
  void drag(const InputEvent& event);
  void release(const InputEvent& event);
  double minimumDistance() const;

  Pose pose_;
  sg::BoundingBox bound_;
  int width_ = 1;
  int height_ = 1;
  double homeAspect_ = 1.0;  // of the last home() or resize

  int buttons_ = 0;  // bit per MouseButton held
  int mods_ = 0;     // modifier bits from the last key or button event
  glm::dvec2 last_{0.0};
  double lastTime_ = 0.0;
  // The last rotating motion, for a throw: angular velocity (axis * radians per second).
  glm::dvec3 spin_{0.0};
  bool lastMotionRotated_ = false;
  bool thrown_ = false;
  double throwTime_ = 0.0;

  bool animating_ = false;
  Pose animationFrom_;
  double animationStart_ = 0.0;
  double animationSeconds_ = 0.0;
};

}  // namespace hes::interact
