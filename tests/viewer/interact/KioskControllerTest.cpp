#include <gtest/gtest.h>

#include <cmath>

#include "interact/KioskController.h"

namespace hes::interact {
namespace {

using Action = KioskAction::Type;

sg::BoundingBox unitBox() {
  sg::BoundingBox b;
  b.expandBy(glm::dvec3(-1.0));
  b.expandBy(glm::dvec3(1.0));
  return b;
}

TrackballManipulator homed() {
  TrackballManipulator m;
  m.setViewport(1280, 720);
  m.home(unitBox(), 1280.0 / 720.0);
  return m;
}

KioskConfig turningConfig() {
  KioskConfig c;
  c.idleRotateAfterS = 20.0;
  c.rotateDegreesPerS = 6.0;
  c.homeAfterS = std::nullopt;
  return c;
}

// The pose of a manipulator at home turned by `degrees` about the up axis.
TrackballManipulator::Pose homeTurnedBy(double degrees) {
  TrackballManipulator m = homed();
  m.rotateAboutUp(glm::radians(degrees));
  return m.pose();
}

double angleBetween(const TrackballManipulator::Pose& a, const TrackballManipulator::Pose& b) {
  return glm::degrees(glm::angle(glm::normalize(b.rotation * glm::conjugate(a.rotation))));
}

TEST(KioskController, IdleTurningStartsExactlyAtTheThreshold) {
  TrackballManipulator m = homed();
  const TrackballManipulator::Pose home = m.pose();
  KioskController kiosk(turningConfig(), m, 0.0);
  for (double t = 0.0; t < 20.0; t += 0.25)
    kiosk.update(t);
  kiosk.update(19.999);
  EXPECT_FALSE(kiosk.turning());
  EXPECT_TRUE(m.pose() == home);
  kiosk.update(20.0);
  EXPECT_TRUE(kiosk.turning());
  EXPECT_TRUE(m.pose() == home);
  // 1.5 s past the threshold, in uneven frames: 9 degrees, as if the threshold had been a frame.
  for (double t : {20.3, 20.31, 20.9, 21.5})
    kiosk.update(t);
  EXPECT_NEAR(angleBetween(home, m.pose()), 9.0, 1e-9);
  EXPECT_NEAR(glm::length(m.eye() -
                          glm::dvec3(homeTurnedBy(9.0).rotation * glm::dvec3(0, 0, m.distance()))),
              0.0, 1e-9);
}

TEST(KioskController, InputStopsTheTurningAndRestartsTheClock) {
  TrackballManipulator m = homed();
  KioskController kiosk(turningConfig(), m, 100.0);
  kiosk.update(125.0);
  ASSERT_TRUE(kiosk.turning());
  EXPECT_EQ(kiosk.handle(InputEvent::mouseMove(10, 10, 125.0)).type, Action::PassThrough);
  EXPECT_EQ(kiosk.lastInputTime(), 125.0);
  EXPECT_FALSE(kiosk.turning());
  const TrackballManipulator::Pose touched = m.pose();
  kiosk.update(126.0);
  kiosk.update(144.9);
  EXPECT_FALSE(kiosk.turning());
  EXPECT_TRUE(m.pose() == touched);
  kiosk.update(146.0);
  EXPECT_TRUE(kiosk.turning());
  EXPECT_NEAR(angleBetween(touched, m.pose()), 6.0, 1e-9);
}

TEST(KioskController, AResizeIsNotSomeoneTouchingIt) {
  TrackballManipulator m = homed();
  KioskController kiosk(turningConfig(), m, 0.0);
  kiosk.handle(InputEvent::resize(800, 600, 10.0));
  EXPECT_EQ(kiosk.lastInputTime(), 0.0);
  kiosk.update(21.0);
  EXPECT_TRUE(kiosk.turning());
}

TEST(KioskController, GoesHomeAfterTheIdleTimeAndTurnsOnFromThere) {
  TrackballManipulator m = homed();
  const TrackballManipulator::Pose home = m.pose();
  KioskConfig config = turningConfig();
  config.homeAfterS = 60.0;
  config.homeAnimationS = 2.0;
  KioskController kiosk(config, m, 0.0);
  // A visitor turned and zoomed it, then left at t = 5.
  m.handle(InputEvent::buttonPress(MouseButton::Left, 640, 360, 4.0));
  m.handle(InputEvent::mouseMove(900, 200, 4.5));
  m.handle(InputEvent::buttonRelease(MouseButton::Left, 900, 200, 5.0));
  kiosk.handle(InputEvent::buttonRelease(MouseButton::Left, 900, 200, 5.0));
  m.handle(InputEvent::scroll(0.0, 2.0, 5.0));
  for (double t = 5.0; t < 65.0; t += 0.5)
    kiosk.update(t);
  EXPECT_TRUE(kiosk.turning());
  EXPECT_FALSE(m.pose() == home);
  kiosk.update(65.0);  // 60 s idle: the glide home starts
  EXPECT_TRUE(kiosk.returningHome());
  EXPECT_FALSE(kiosk.turning());
  kiosk.update(66.0);
  EXPECT_TRUE(m.animating());
  kiosk.update(67.0);  // arrived, exactly
  EXPECT_FALSE(kiosk.returningHome());
  EXPECT_TRUE(m.pose() == home);
  kiosk.update(68.0);  // turning resumes from home, counted from the arrival
  EXPECT_NEAR(angleBetween(home, m.pose()), 6.0, 1e-9);
  EXPECT_NEAR(m.distance(), home.distance, 1e-12);
  // Once per idle spell: no second trip home.
  kiosk.update(200.0);
  EXPECT_FALSE(kiosk.returningHome());
}

TEST(KioskController, WithoutTurningItStaysAtHome) {
  TrackballManipulator m = homed();
  const TrackballManipulator::Pose home = m.pose();
  KioskConfig config;
  config.idleRotateAfterS = std::nullopt;
  config.homeAfterS = 30.0;
  KioskController kiosk(config, m, 0.0);
  m.rotateAboutUp(1.0);
  kiosk.update(29.0);
  EXPECT_FALSE(m.pose() == home);
  kiosk.update(30.0);
  kiosk.update(31.0);
  kiosk.update(300.0);
  EXPECT_TRUE(m.pose() == home);
}

TEST(KioskController, InputDuringTheGlideHomeHandsControlBack) {
  TrackballManipulator m = homed();
  KioskConfig config = turningConfig();
  config.homeAfterS = 10.0;
  KioskController kiosk(config, m, 0.0);
  m.rotateAboutUp(1.0);
  kiosk.update(10.5);
  ASSERT_TRUE(m.animating());
  kiosk.handle(InputEvent::keyPress(key::A + ('w' - 'a'), 10.6));
  EXPECT_FALSE(m.animating());
  EXPECT_FALSE(kiosk.returningHome());
}

TEST(KioskController, TheChordExitsOnlyWithAllItsKeysInAnyOrder) {
  TrackballManipulator m = homed();
  KioskController kiosk(KioskConfig{}, m, 0.0);  // ctrl+alt+shift+q
  EXPECT_EQ(kiosk.handle(InputEvent::keyPress(key::LeftControl, 1.0)).type, Action::Swallow);
  EXPECT_EQ(kiosk.handle(InputEvent::keyPress(key::RightAlt, 1.1, mod::Control)).type,
            Action::Swallow);
  EXPECT_EQ(kiosk.handle(InputEvent::keyPress(key::Q, 1.2, mod::Control | mod::Alt)).type,
            Action::Swallow);  // shift missing
  EXPECT_EQ(kiosk.handle(InputEvent::keyRelease(key::Q, 1.3, mod::Control | mod::Alt)).type,
            Action::Swallow);
  EXPECT_EQ(kiosk.handle(InputEvent::keyPress(key::LeftShift, 1.4, mod::Control | mod::Alt)).type,
            Action::Swallow);
  EXPECT_EQ(
      kiosk.handle(InputEvent::keyPress(key::Q, 1.5, mod::Control | mod::Alt | mod::Shift)).type,
      Action::Exit);

  // q first, modifiers after: the last one completes it.
  KioskController other(KioskConfig{}, m, 0.0);
  other.handle(InputEvent::keyPress(key::Q, 1.0));
  other.handle(InputEvent::keyPress(key::RightShift, 1.1));
  other.handle(InputEvent::keyPress(key::LeftAlt, 1.2));
  EXPECT_EQ(other.handle(InputEvent::keyPress(key::RightControl, 1.3)).type, Action::Exit);
}

TEST(KioskController, AReleasedKeyNoLongerCounts) {
  TrackballManipulator m = homed();
  KioskController kiosk(KioskConfig{}, m, 0.0);
  kiosk.handle(InputEvent::keyPress(key::LeftControl, 1.0));
  kiosk.handle(InputEvent::keyPress(key::LeftAlt, 1.1));
  kiosk.handle(InputEvent::keyPress(key::LeftShift, 1.2));
  kiosk.handle(InputEvent::keyRelease(key::LeftShift, 1.3));
  EXPECT_NE(kiosk.handle(InputEvent::keyPress(key::Q, 1.4)).type, Action::Exit);
  EXPECT_NE(kiosk.handle(InputEvent::keyRepeat(key::Q, 1.5)).type, Action::Exit);
}

TEST(KioskController, ViewerKeysThatLeaveOrResizeAreSwallowed) {
  TrackballManipulator m = homed();
  KioskController kiosk(KioskConfig{}, m, 0.0);
  EXPECT_EQ(kiosk.handle(InputEvent::keyPress(key::Escape, 1.0)).type, Action::Swallow);
  EXPECT_EQ(kiosk.handle(InputEvent::keyRelease(key::Escape, 1.1)).type, Action::Swallow);
  EXPECT_EQ(kiosk.handle(InputEvent::keyPress(key::Q, 1.2)).type, Action::Swallow);
  EXPECT_EQ(kiosk.handle(InputEvent::keyPress(key::F, 1.3)).type, Action::Swallow);
  EXPECT_EQ(kiosk.handle(InputEvent::keyPress(key::A + ('w' - 'a'), 1.4)).type,
            Action::PassThrough);
  EXPECT_EQ(kiosk.handle(InputEvent::keyPress(key::Space, 1.5)).type, Action::PassThrough);
  EXPECT_EQ(kiosk.handle(InputEvent::buttonPress(MouseButton::Left, 5, 5, 1.6)).type,
            Action::PassThrough);
  EXPECT_EQ(kiosk.handle(InputEvent::scroll(0, 1, 1.7)).type, Action::PassThrough);
}

TEST(KioskController, HealthKeysSetTheirState) {
  TrackballManipulator m = homed();
  KioskConfig config;
  config.healthKeys = KioskConfig::defaultHealthKeys();
  HealthKey custom;
  custom.key = keyFromName("F5");
  custom.youngsModulusKPa = 42.0;
  config.healthKeys.push_back(custom);
  KioskController kiosk(config, m, 0.0);
  const KioskAction f2 = kiosk.handle(InputEvent::keyPress(key::D0 + 2, 1.0));
  ASSERT_EQ(f2.type, Action::SetHealth);
  ASSERT_TRUE(f2.health);
  EXPECT_EQ(f2.health->preset, "F2");
  EXPECT_EQ(f2.health->youngsModulusKPa, 7.5);
  EXPECT_EQ(kiosk.handle(InputEvent::keyRepeat(key::D0 + 2, 1.1)).type, Action::Swallow);
  EXPECT_EQ(kiosk.handle(InputEvent::keyRelease(key::D0 + 2, 1.2)).type, Action::Swallow);
  const KioskAction f4 = kiosk.handle(InputEvent::keyPress(key::D0 + 4, 2.0));
  ASSERT_EQ(f4.type, Action::SetHealth);
  EXPECT_EQ(f4.health->youngsModulusKPa, 13.0);
  const KioskAction f0 = kiosk.handle(InputEvent::keyPress(key::D0 + 1, 2.5));
  ASSERT_EQ(f0.type, Action::SetHealth);
  EXPECT_EQ(f0.health->youngsModulusKPa, 5.0);
  const KioskAction kpa = kiosk.handle(InputEvent::keyPress(key::F1 + 4, 3.0));
  ASSERT_EQ(kpa.type, Action::SetHealth);
  EXPECT_EQ(kpa.health->youngsModulusKPa, 42.0);
  EXPECT_EQ(kiosk.handle(InputEvent::keyPress(key::D0 + 6, 4.0)).type, Action::PassThrough);
}

TEST(KioskController, AMessageLastsTheConfiguredTime) {
  TrackballManipulator m = homed();
  KioskConfig config;
  config.messageSeconds = 5.0;
  KioskController kiosk(config, m, 0.0);
  EXPECT_TRUE(kiosk.message().empty());
  kiosk.showMessage("haptic device unplugged", 10.0);
  EXPECT_EQ(kiosk.message(), "haptic device unplugged");
  kiosk.update(14.99);
  EXPECT_EQ(kiosk.message(), "haptic device unplugged");
  kiosk.showMessage("could not load b.osgt, showing the last model", 14.5);  // replaces it
  kiosk.update(19.25);
  EXPECT_EQ(kiosk.message(), "could not load b.osgt, showing the last model");
  kiosk.update(19.5);
  EXPECT_TRUE(kiosk.message().empty());
}

TEST(KioskController, TheWindowIsFullscreenOnTheConfiguredMonitorWithoutACursor) {
  TrackballManipulator m = homed();
  KioskConfig config;
  config.monitor = 2;
  KioskController kiosk(config, m, 0.0);
  const KioskWindow window = kiosk.window();
  EXPECT_EQ(window.monitor, 2);
  EXPECT_TRUE(window.fullscreen);
  EXPECT_TRUE(window.cursorHidden);
  EXPECT_FALSE(window.decorated);
}

}  // namespace
}  // namespace hes::interact
