// The eye matrices of stereo, against what OpenSceneGraph's monitor stereo gives: both eyes agree
// on the fusion plane, nearer points lie further right in the left eye, the parallax grows
// linearly with the eye separation, and no separation is mono.

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "render/StereoCameras.h"
#include "render/StereoSettings.h"

namespace {

using hes::render::Eye;
using hes::render::StereoCameras;
using hes::render::StereoMode;
using hes::render::StereoSettings;
using hes::render::ViewCamera;

// A camera at (0, -10, 0) looking along +y, +z up, as a home view.
ViewCamera camera() {
  ViewCamera c;
  c.viewMatrix = glm::lookAt(glm::dvec3(0, -10, 0), glm::dvec3(0), glm::dvec3(0, 0, 1));
  c.zNear = 0.5;
  c.zFar = 100.0;
  return c;
}

StereoSettings settings(double separation = 0.05, bool swap = false) {
  StereoSettings s;
  s.mode = StereoMode::Anaglyph;
  s.eyeSeparation = separation;
  s.swapEyes = swap;
  return s;
}

// Where a world point lands in an eye, in normalized device coordinates.
glm::dvec2 ndc(const StereoCameras& cameras, Eye eye, const glm::dvec3& point) {
  const auto m = cameras.eye(eye, 16.0 / 9.0);
  const glm::dvec4 clip = m.projection * m.view * glm::dvec4(point, 1.0);
  return glm::dvec2(clip) / clip.w;
}

// Left eye x minus right eye x of a point at `depth` along the view axis, offset sideways.
double parallax(const StereoCameras& cameras, double depth) {
  const glm::dvec3 p(0.7, depth - 10.0, -0.3);
  return ndc(cameras, Eye::Left, p).x - ndc(cameras, Eye::Right, p).x;
}

TEST(StereoCameras, APointOnTheFusionPlaneProjectsToTheSamePlaceInBothEyes) {
  const StereoCameras cameras(settings(), camera(), 12.0);
  for (const glm::dvec3 p : {glm::dvec3(0, 2, 0), glm::dvec3(1.5, 2, -0.8), glm::dvec3(-3, 2, 2)}) {
    const glm::dvec2 l = ndc(cameras, Eye::Left, p);
    const glm::dvec2 r = ndc(cameras, Eye::Right, p);
    EXPECT_NEAR(l.x, r.x, 1e-12);
    EXPECT_NEAR(l.y, r.y, 1e-12);
  }
}

TEST(StereoCameras, ANearerPointLiesFurtherRightInTheLeftEyeAndAFartherOneFurtherLeft) {
  const StereoCameras cameras(settings(), camera(), 12.0);
  EXPECT_GT(parallax(cameras, 8.0), 0.01) << "in front of the screen: crossed parallax";
  EXPECT_LT(parallax(cameras, 20.0), -0.01) << "behind the screen: uncrossed parallax";
  // Vertical positions agree everywhere: the eyes sit side by side.
  const glm::dvec3 p(0.7, -2.0, 1.3);
  EXPECT_NEAR(ndc(cameras, Eye::Left, p).y, ndc(cameras, Eye::Right, p).y, 1e-12);
}

TEST(StereoCameras, TheParallaxIsOsgsAndScalesLinearlyWithTheEyeSeparation) {
  const double fusion = 12.0, depth = 8.0;
  const StereoCameras one(settings(0.05), camera(), fusion);
  const StereoCameras two(settings(0.10), camera(), fusion);
  const double p1 = parallax(one, depth);
  EXPECT_NEAR(parallax(two, depth), 2.0 * p1, 1e-12);
  // OSG: eyes iod * f / sd apart and frusta sheared by iod / (2 sd): in NDC the parallax is
  // P00 * (iod / sd) * (f - d) / d.
  const double p00 = one.eye(Eye::Left, 16.0 / 9.0).projection[0][0];
  EXPECT_NEAR(p1, p00 * (0.05 / 0.5) * (fusion - depth) / depth, 1e-12);
  // The screen distance divides: twice as far, half the parallax.
  StereoSettings far = settings(0.05);
  far.screenDistance = 1.0;
  EXPECT_NEAR(parallax(StereoCameras(far, camera(), fusion), depth), 0.5 * p1, 1e-12);
}

TEST(StereoCameras, TheEyesSitHalfTheScaledSeparationEitherSideOfTheCamera) {
  const double fusion = 12.0;
  const StereoCameras cameras(settings(0.05), camera(), fusion);
  const double half = 0.5 * 0.05 * fusion / 0.5;  // OSG's eye offset
  const auto eyeOf = [&](Eye e) { return glm::dvec3(glm::inverse(cameras.eye(e, 1.0).view)[3]); };
  // The camera's right is +x.
  EXPECT_NEAR(glm::distance(eyeOf(Eye::Left), glm::dvec3(-half, -10, 0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::distance(eyeOf(Eye::Right), glm::dvec3(half, -10, 0)), 0.0, 1e-12);
}

TEST(StereoCameras, SwappingOrANegativeSeparationExchangesTheEyes) {
  const StereoCameras normal(settings(0.05), camera(), 12.0);
  const StereoCameras swapped(settings(0.05, true), camera(), 12.0);
  const StereoCameras negative(settings(-0.05), camera(), 12.0);
  EXPECT_NEAR(parallax(swapped, 8.0), -parallax(normal, 8.0), 1e-12);
  EXPECT_NEAR(parallax(negative, 8.0), -parallax(normal, 8.0), 1e-12);
  EXPECT_EQ(swapped.eye(Eye::Left, 1.0).view, normal.eye(Eye::Right, 1.0).view);
  EXPECT_EQ(swapped.eye(Eye::Left, 1.0).projection, normal.eye(Eye::Right, 1.0).projection);
}

TEST(StereoCameras, NoSeparationOrMonoIsTheCameraItself) {
  const ViewCamera c = camera();
  for (const StereoSettings& s : {settings(0.0), StereoSettings{}}) {
    const StereoCameras cameras(s, c, 12.0);
    for (Eye e : {Eye::Left, Eye::Right}) {
      const auto m = cameras.eye(e, 1.5);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          EXPECT_NEAR(m.view[i][j], c.viewMatrix[i][j], 1e-12);
          EXPECT_NEAR(m.projection[i][j], c.projectionMatrix(1.5)[i][j], 1e-12);
        }
    }
  }
}

TEST(StereoCameras, TheFusionDistanceIsTheDistanceToTheBoundsCentre) {
  sg::BoundingBox box;
  EXPECT_EQ(StereoCameras::fusionDistanceTo(camera(), box, 0.5), 0.5) << "no bound: the screen";
  box.expandBy(glm::dvec3(-1, 4, -1));
  box.expandBy(glm::dvec3(1, 6, 1));
  EXPECT_NEAR(StereoCameras::fusionDistanceTo(camera(), box, 0.5), 15.0, 1e-12);
}

TEST(StereoSettings, ParsesTheModeNamesAndNothingElse) {
  for (StereoMode mode : {StereoMode::Mono, StereoMode::Anaglyph, StereoMode::SideBySide,
                          StereoMode::OverUnder, StereoMode::Interlaced, StereoMode::QuadBuffer}) {
    const auto parsed = hes::render::parseStereoMode(hes::render::stereoModeName(mode));
    ASSERT_TRUE(parsed.has_value()) << hes::render::stereoModeName(mode);
    EXPECT_EQ(*parsed, mode);
  }
  EXPECT_EQ(hes::render::parseStereoMode("side-by-side"), StereoMode::SideBySide);
  for (const char* bad : {"", "Anaglyph", "sidebyside", "quad", "none", "anaglyph "})
    EXPECT_FALSE(hes::render::parseStereoMode(bad).has_value()) << bad;
  EXPECT_NE(hes::render::stereoModeNames().find("over-under"), std::string::npos);
  const StereoSettings defaults;
  EXPECT_EQ(defaults.eyeSeparation, 0.05);  // osg::DisplaySettings
  EXPECT_EQ(defaults.screenDistance, 0.5);
}

}  // namespace
