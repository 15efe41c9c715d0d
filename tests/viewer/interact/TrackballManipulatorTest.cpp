#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "interact/Keys.h"
#include "interact/TrackballManipulator.h"
#include "render/ViewCamera.h"

namespace hes::interact {
namespace {

using Type = InputEvent::Type;

sg::BoundingBox box(glm::dvec3 min, glm::dvec3 max) {
  sg::BoundingBox b;
  b.expandBy(min);
  b.expandBy(max);
  return b;
}

// The manipulator at home on a box around the origin in an 800x600 window.
TrackballManipulator atHome(int width = 800, int height = 600) {
  TrackballManipulator m;
  m.setViewport(width, height);
  m.home(box({-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}), double(width) / height);
  return m;
}

void drag(TrackballManipulator& m, MouseButton button, glm::dvec2 from, glm::dvec2 to, double t0,
          double t1, double releaseAt, int mods = 0) {
  m.handle(InputEvent::buttonPress(button, from.x, from.y, t0, mods));
  m.handle(InputEvent::mouseMove(to.x, to.y, t1, mods));
  m.handle(InputEvent::buttonRelease(button, to.x, to.y, releaseAt, mods));
}

double angleBetween(const glm::dquat& a, const glm::dquat& b) {
  return glm::angle(glm::normalize(b * glm::conjugate(a)));
}

void expectMatrixNear(const glm::dmat4& a, const glm::dmat4& b, double tolerance) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "[" << c << "][" << r << "]";
}

TEST(TrackballManipulator, HomeIsViewCameraHome) {
  const sg::BoundingBox bound = box({-3.0, 2.0, 10.0}, {7.0, 5.0, 31.0});
  for (double aspect : {16.0 / 9.0, 1.0, 0.5}) {
    render::ViewCamera camera;
    camera.home(bound, aspect);
    TrackballManipulator m;
    m.home(bound, aspect);
    expectMatrixNear(m.viewMatrix(), camera.viewMatrix, 1e-12 * 100.0);
    EXPECT_NEAR(glm::length(m.eye() - camera.eye()), 0.0, 1e-10);
  }
}

TEST(TrackballManipulator, HomeOfAnEmptySceneIsViewCameraHome) {
  render::ViewCamera camera;
  camera.home(sg::BoundingBox{}, 4.0 / 3.0);
  TrackballManipulator m;
  m.home(sg::BoundingBox{}, 4.0 / 3.0);
  expectMatrixNear(m.viewMatrix(), camera.viewMatrix, 1e-12);
}

TEST(TrackballManipulator, HorizontalDragTurnsTheModelWithTheCursorByTheTrackballAngle) {
  TrackballManipulator m = atHome(800, 800);
  const glm::dvec3 eyeBefore = m.eye();
  // From the middle to 40 px right: normalised (0, 0) -> (0.1, 0).
  drag(m, MouseButton::Left, {400, 400}, {440, 400}, 0.0, 0.1, 1.0);
  const double r = 0.8;
  const glm::dvec3 p1(0.0, 0.0, r);
  const glm::dvec3 p2(0.1, 0.0, std::sqrt(r * r - 0.01));
  const double expected = std::asin(glm::length(p2 - p1) / (2.0 * r));
  const glm::dvec3 before = glm::normalize(eyeBefore - m.center());
  const glm::dvec3 after = glm::normalize(m.eye() - m.center());
  EXPECT_NEAR(std::acos(glm::dot(before, after)), expected, 1e-9);
  // About the vertical: the eye stays level and the distance is kept.
  EXPECT_NEAR(m.eye().z, 0.0, 1e-9);
  EXPECT_NEAR(glm::length(m.eye() - m.center()), glm::length(eyeBefore), 1e-9);
  // The model follows the cursor: its front point moves right in the view, the camera left.
  const glm::dvec3 front = m.center() + before;
  EXPECT_GT((m.viewMatrix() * glm::dvec4(front, 1.0)).x, 0.0);
  EXPECT_LT(m.eye().x, 0.0);
  EXPECT_FALSE(m.thrown());
}

TEST(TrackballManipulator, UpwardDragTurnsTheFrontUp) {
  TrackballManipulator m = atHome(800, 800);
  const glm::dvec3 front = m.center() + glm::normalize(m.eye() - m.center());
  drag(m, MouseButton::Left, {400, 400}, {400, 300}, 0.0, 0.1, 1.0);  // y down in pixels
  EXPECT_GT((m.viewMatrix() * glm::dvec4(front, 1.0)).y, 0.0);
  EXPECT_LT(m.eye().z, 0.0);  // the camera went under
  EXPECT_NEAR(m.eye().x, 0.0, 1e-9);
}

TEST(TrackballManipulator, PanKeepsThePointUnderTheCursor) {
  struct Way {
    MouseButton button;
    int mods;
  };
  for (const Way way :
       {Way{MouseButton::Middle, 0}, Way{MouseButton::Left, mod::Control},
        Way{MouseButton::Left, mod::Shift}, Way{MouseButton::Right, mod::Control}}) {
    TrackballManipulator m = atHome(800, 600);
    const glm::dvec3 centerBefore = m.center();
    const glm::dvec3 viewDirection = glm::normalize(m.center() - m.eye());
    const double distanceBefore = m.distance();
    drag(m, way.button, {400, 300}, {500, 250}, 0.0, 0.1, 1.0, way.mods);
    // The old centre now lies under the cursor: normalised (0.25, 1/6).
    const glm::dmat4 projection =
        glm::perspective(glm::radians(m.fovyDegrees), 800.0 / 600.0, 0.1, 100.0);
    const glm::dvec4 clip = projection * m.viewMatrix() * glm::dvec4(centerBefore, 1.0);
    EXPECT_NEAR(clip.x / clip.w, 0.25, 1e-9);
    EXPECT_NEAR(clip.y / clip.w, 1.0 / 6.0, 1e-9);
    // In the screen plane, by the world size of the motion at the centre's depth.
    const glm::dvec3 moved = m.center() - centerBefore;
    EXPECT_NEAR(glm::dot(moved, viewDirection), 0.0, 1e-12);
    const double halfHeight = distanceBefore * std::tan(glm::radians(15.0));
    EXPECT_NEAR(moved.x, -0.25 * halfHeight * 800.0 / 600.0, 1e-12);
    EXPECT_NEAR(moved.z, -(1.0 / 6.0) * halfHeight, 1e-12);
    EXPECT_DOUBLE_EQ(m.distance(), distanceBefore);
  }
}

TEST(TrackballManipulator, RightDragZoomsMultiplicatively) {
  TrackballManipulator m = atHome(800, 800);
  const double d0 = m.distance();
  drag(m, MouseButton::Right, {400, 400}, {400, 320}, 0.0, 0.1, 1.0);  // up by 0.2
  EXPECT_NEAR(m.distance(), d0 * 1.2, 1e-12);
  drag(m, MouseButton::Right, {400, 400}, {400, 600}, 2.0, 2.1, 3.0);  // down by 0.5
  EXPECT_NEAR(m.distance(), d0 * 1.2 * 0.5, 1e-12);
  // A drag of more than the whole height would make the factor negative: it stops short.
  drag(m, MouseButton::Right, {400, 0}, {400, 2000}, 4.0, 4.1, 5.0);
  EXPECT_GT(m.distance(), 0.0);
  EXPECT_NEAR(m.distance(), 0.05 * std::sqrt(3.0), 1e-12);
}

TEST(TrackballManipulator, ScrollZoomsLikeOsgAndNeverReachesTheCentre) {
  TrackballManipulator m = atHome();
  const double d0 = m.distance();
  m.handle(InputEvent::scroll(0.0, 1.0, 0.0));
  EXPECT_NEAR(m.distance(), d0 * 1.1, 1e-12);
  m.handle(InputEvent::scroll(0.0, -1.0, 0.1));
  EXPECT_NEAR(m.distance(), d0 * 1.1 * 0.9, 1e-12);
  for (int i = 0; i < 1000; ++i)
    m.handle(InputEvent::scroll(0.0, -1.0, 1.0 + i));
  EXPECT_GT(m.distance(), 0.0);
  EXPECT_GE(m.distance(), 0.05 * std::sqrt(3.0) * (1.0 - 1e-12));
  m.handle(InputEvent::scroll(0.0, -20.0, 2000.0));  // factor 1 - 2 < 0
  EXPECT_GT(m.distance(), 0.0);
}

TEST(TrackballManipulator, ThrowKeepsTurningAtTheDragsRateUntilAPress) {
  TrackballManipulator m = atHome(800, 800);
  m.handle(InputEvent::buttonPress(MouseButton::Left, 400, 400, 0.0));
  m.handle(InputEvent::mouseMove(410, 400, 0.01));
  const glm::dquat afterDrag = m.rotation();
  const double dragAngle = angleBetween(atHome(800, 800).rotation(), afterDrag);
  m.handle(InputEvent::buttonRelease(MouseButton::Left, 410, 400, 0.015));
  ASSERT_TRUE(m.thrown());
  m.update(1.015);
  const glm::dquat at1 = m.rotation();
  // One second of spin is the drag's angle over its 0.01 s.
  EXPECT_NEAR(angleBetween(afterDrag, at1), std::fmod(dragAngle * 100.0, 2.0 * M_PI), 1e-6);
  m.update(1.115);
  EXPECT_NEAR(angleBetween(at1, m.rotation()), dragAngle * 10.0, 1e-9);
  m.update(5.0);
  EXPECT_TRUE(m.thrown());
  m.handle(InputEvent::buttonPress(MouseButton::Left, 100, 100, 5.0));
  EXPECT_FALSE(m.thrown());
  const glm::dquat stopped = m.rotation();
  m.update(6.0);
  EXPECT_EQ(m.rotation(), stopped);
}

TEST(TrackballManipulator, NoThrowAfterAPauseOrWhenDisabled) {
  TrackballManipulator paused = atHome(800, 800);
  drag(paused, MouseButton::Left, {400, 400}, {410, 400}, 0.0, 0.01, 0.5);
  EXPECT_FALSE(paused.thrown());
  TrackballManipulator disabled = atHome(800, 800);
  disabled.allowThrow = false;
  drag(disabled, MouseButton::Left, {400, 400}, {410, 400}, 0.0, 0.01, 0.015);
  EXPECT_FALSE(disabled.thrown());
  const glm::dquat still = disabled.rotation();
  disabled.update(3.0);
  EXPECT_EQ(disabled.rotation(), still);
  // A pan released in motion does not drift.
  TrackballManipulator panned = atHome(800, 800);
  drag(panned, MouseButton::Middle, {400, 400}, {410, 400}, 0.0, 0.01, 0.015);
  EXPECT_FALSE(panned.thrown());
}

TEST(TrackballManipulator, AnimateHomeGlidesAndEndsExactlyAtHome) {
  TrackballManipulator m = atHome(800, 600);
  const TrackballManipulator::Pose home = m.pose();
  drag(m, MouseButton::Left, {400, 300}, {700, 100}, 0.0, 0.1, 1.0);
  drag(m, MouseButton::Middle, {400, 300}, {300, 400}, 1.0, 1.1, 2.0);
  m.handle(InputEvent::scroll(0.0, 3.0, 2.0));
  const TrackballManipulator::Pose away = m.pose();
  ASSERT_FALSE(away == home);
  m.animateHome(2.0, 10.0);
  EXPECT_TRUE(m.animating());
  m.update(10.0);
  EXPECT_TRUE(m.pose() == away);
  m.update(11.0);
  const TrackballManipulator::Pose half = m.pose();
  EXPECT_GT(angleBetween(away.rotation, half.rotation), 1e-3);
  EXPECT_GT(angleBetween(half.rotation, home.rotation), 1e-3);
  EXPECT_LT(half.distance, away.distance);
  EXPECT_GT(half.distance, home.distance);
  m.update(12.0);
  EXPECT_FALSE(m.animating());
  EXPECT_TRUE(m.pose() == home);
  EXPECT_EQ(m.viewMatrix(), atHome(800, 600).viewMatrix());
}

TEST(TrackballManipulator, RotateAboutUpTurnsTheModelCounterClockwiseSeenFromAbove) {
  TrackballManipulator m = atHome();
  drag(m, MouseButton::Left, {400, 300}, {450, 200}, 0.0, 0.1, 1.0);  // some tilt
  const glm::dmat4 before = m.viewMatrix();
  const double angle = glm::radians(30.0);
  m.rotateAboutUp(angle);
  const glm::dvec3 c = m.center();
  const glm::dmat4 turnModel = glm::translate(glm::dmat4(1.0), c) *
                               glm::rotate(glm::dmat4(1.0), angle, glm::dvec3(0, 0, 1)) *
                               glm::translate(glm::dmat4(1.0), -c);
  expectMatrixNear(m.viewMatrix(), before * turnModel, 1e-12);
}

TEST(TrackballManipulator, SpaceGoesHome) {
  TrackballManipulator m = atHome();
  const glm::dmat4 home = m.viewMatrix();
  drag(m, MouseButton::Left, {400, 300}, {450, 200}, 0.0, 0.1, 1.0);
  ASSERT_NE(m.viewMatrix(), home);
  EXPECT_TRUE(m.handle(InputEvent::keyPress(key::Space, 2.0)));
  EXPECT_EQ(m.viewMatrix(), home);
}

TEST(TrackballManipulator, MotionWithoutAButtonDoesNothing) {
  TrackballManipulator m = atHome();
  const glm::dmat4 home = m.viewMatrix();
  EXPECT_FALSE(m.handle(InputEvent::mouseMove(10, 10, 0.0)));
  EXPECT_FALSE(m.handle(InputEvent::mouseMove(700, 500, 0.1)));
  EXPECT_FALSE(m.handle(InputEvent::buttonRelease(MouseButton::Left, 700, 500, 0.2)));
  EXPECT_EQ(m.viewMatrix(), home);
}

}  // namespace
}  // namespace hes::interact
