// Stereo frames on llvmpipe: the eyes differ by a horizontal shift whose sign and size follow the
// eye separation, and each mode puts each eye where it belongs (anaglyph's channels, the halves
// of side-by-side and over-under, interlaced rows, quad-buffer's fallback offscreen).
// HES_TEST_IMAGE_DIR=/some/folder keeps the frames.

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>

#include "ImageMeasures.h"
#include "OffscreenFixture.h"
#include "TestShapes.h"
#include "render/StereoCameras.h"
#include "render/StereoRenderer.h"
#include "sg/nodes/Group.h"
#include "sg/nodes/Transform.h"

namespace {

using hes::render::Eye;
using hes::render::Renderer;
using hes::render::StereoCameras;
using hes::render::StereoMode;
using hes::render::StereoRenderer;
using hes::render::StereoSettings;
using hes_test::ImageMeasures;
const glm::ivec3 kBlack(0, 0, 0);

class StereoImage : public hes_test::OffscreenFixture {
 protected:
  void SetUp() override {
    OffscreenFixture::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    auto made = StereoRenderer::create();
    ASSERT_TRUE(std::holds_alternative<std::unique_ptr<StereoRenderer>>(made))
        << std::get<std::string>(made);
    stereo = std::move(std::get<0>(made));
    // A sphere 10 in front of the camera and a speck hidden behind it at 15, so that the
    // bound's centre, the fusion plane, lies behind the sphere: the sphere is in front of the
    // screen.
    scene = sg::Group::create();
    scene->addChild(hes_test::makeSphere(1.0));
    auto behind = sg::Transform::create();
    behind->matrix = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 5, 0));
    behind->addChild(hes_test::makeSphere(0.01, 8, 4));
    scene->addChild(behind);
    camera.viewMatrix = glm::lookAt(glm::dvec3(0, -10, 0), glm::dvec3(0), glm::dvec3(0, 0, 1));
    camera.zNear = 1.0;
    camera.zFar = 100.0;
    camera.clearColor = glm::vec4(0, 0, 0, 1);
  }
  void TearDown() override {
    stereo.reset();
    OffscreenFixture::TearDown();
  }

  static StereoSettings settings(StereoMode mode, double separation = 0.05, bool swap = false) {
    StereoSettings s;
    s.mode = mode;
    s.eyeSeparation = separation;
    s.swapEyes = swap;
    return s;
  }

  // One eye alone, drawn into `area` of a black frame with a projection of `aspect` (by
  // default the area's).
  sg::ref_ptr<sg::Image> renderEye(Eye eye, const StereoSettings& s,
                                   glm::ivec4 area = glm::ivec4(0, 0, kSize, kSize),
                                   double aspect = 0.0) {
    target->bind();
    renderer->beginFrame(*scene);
    const StereoCameras cameras(
        s, camera,
        StereoCameras::fusionDistanceTo(camera, renderer->drawList().bound, s.screenDistance));
    const auto m = cameras.eye(eye, aspect > 0.0 ? aspect : double(area.z) / area.w);
    Renderer::clear(glm::ivec4(0, 0, kSize, kSize), camera.clearColor);
    renderer->drawView(m.view, m.projection, area);
    renderer->endFrame();
    renderer->finish();
    return target->readImage();
  }

  sg::ref_ptr<sg::Image> renderStereo(const StereoSettings& s) {
    target->bind();
    stereo->render(*renderer, *scene, camera, glm::ivec4(0, 0, kSize, kSize), s);
    renderer->finish();
    return target->readImage();
  }

  // Where the sphere's centre lands in each eye, left minus right, in pixels of the full frame.
  double predictedShift(const StereoSettings& s) {
    renderer->beginFrame(*scene);
    const StereoCameras cameras(
        s, camera,
        StereoCameras::fusionDistanceTo(camera, renderer->drawList().bound, s.screenDistance));
    renderer->endFrame();
    double x[2];
    for (Eye eye : {Eye::Left, Eye::Right}) {
      const auto m = cameras.eye(eye, 1.0);
      const glm::dvec4 clip = m.projection * m.view * glm::dvec4(0, 0, 0, 1);
      x[eye == Eye::Left ? 0 : 1] = clip.x / clip.w * kSize * 0.5;
    }
    return x[0] - x[1];
  }

  std::unique_ptr<StereoRenderer> stereo;
  sg::ref_ptr<sg::Group> scene;
  hes::render::ViewCamera camera;
};

// Image rows [y, y + h) and columns [x, x + w) (top-left origin).
sg::ref_ptr<sg::Image> crop(const sg::Image& image, int x, int y, int w, int h) {
  auto out = sg::Image::create(w, h, 3, sg::PixelType::UInt8);
  for (int row = 0; row < h; ++row)
    std::memcpy(out->data.data() + std::size_t(row) * out->rowBytes(),
                image.data.data() + std::size_t(y + row) * image.rowBytes() + std::size_t(x) * 3,
                std::size_t(w) * 3);
  return out;
}

const std::uint8_t* pixel(const sg::Image& image, int x, int y) {
  return image.data.data() + std::size_t(y) * image.rowBytes() + std::size_t(x) * 3;
}

bool lit(const std::uint8_t* p) {
  return p[0] > 8 || p[1] > 8 || p[2] > 8;
}

TEST_F(StereoImage, TheEyesDifferByAHorizontalShiftThatFollowsTheEyeSeparation) {
  const StereoSettings normal = settings(StereoMode::Anaglyph);
  const auto left = renderEye(Eye::Left, normal);
  const auto right = renderEye(Eye::Right, normal);
  keep(*left, "stereo_left_eye");
  keep(*right, "stereo_right_eye");
  const auto l = ImageMeasures::of(*left, kBlack);
  const auto r = ImageMeasures::of(*right, kBlack);
  ASSERT_GT(l.coverage, 0.05);
  ASSERT_GT(r.coverage, 0.05);
  const double shift = l.centroid.x - r.centroid.x;
  const double predicted = predictedShift(normal);
  EXPECT_GT(predicted, 5.0) << "the sphere lies in front of the fusion plane";
  EXPECT_NEAR(shift, predicted, 1.5) << "nearer than the screen: further right in the left eye";
  EXPECT_NEAR(l.centroid.y, r.centroid.y, 0.5) << "no vertical parallax";

  const StereoSettings doubled = settings(StereoMode::Anaglyph, 0.10);
  const double shift2 = ImageMeasures::of(*renderEye(Eye::Left, doubled), kBlack).centroid.x -
                        ImageMeasures::of(*renderEye(Eye::Right, doubled), kBlack).centroid.x;
  EXPECT_NEAR(shift2, 2.0 * shift, 0.1 * shift + 1.0);

  for (const StereoSettings& opposite :
       {settings(StereoMode::Anaglyph, 0.05, true), settings(StereoMode::Anaglyph, -0.05)}) {
    const double back = ImageMeasures::of(*renderEye(Eye::Left, opposite), kBlack).centroid.x -
                        ImageMeasures::of(*renderEye(Eye::Right, opposite), kBlack).centroid.x;
    EXPECT_NEAR(back, -shift, 0.5);
  }

  const StereoSettings none = settings(StereoMode::Anaglyph, 0.0);
  EXPECT_EQ(
      hes_test::differentFraction(*renderEye(Eye::Left, none), *renderEye(Eye::Right, none), 0),
      0.0);
}

TEST_F(StereoImage, MonoThroughTheStereoRendererIsTheRenderersFrame) {
  const auto viaStereo = renderStereo(settings(StereoMode::Mono));
  const auto direct = render(*scene, camera);
  EXPECT_GT(ImageMeasures::of(*direct, kBlack).coverage, 0.05);
  EXPECT_EQ(hes_test::differentFraction(*viaStereo, *direct, 0), 0.0);
}

TEST_F(StereoImage, AnaglyphPutsTheLeftEyeInRedAndTheRightInGreenAndBlue) {
  const StereoSettings s = settings(StereoMode::Anaglyph);
  const auto left = renderEye(Eye::Left, s);
  const auto right = renderEye(Eye::Right, s);
  const auto anaglyph = renderStereo(s);
  keep(*anaglyph, "stereo_anaglyph");
  EXPECT_EQ(stereo->lastMode(), StereoMode::Anaglyph);
  int leftOnly = 0, rightOnly = 0, both = 0, mismatched = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const std::uint8_t* a = pixel(*anaglyph, x, y);
      const std::uint8_t* l = pixel(*left, x, y);
      const std::uint8_t* r = pixel(*right, x, y);
      if (std::abs(a[0] - l[0]) > 1 || std::abs(a[1] - r[1]) > 1 || std::abs(a[2] - r[2]) > 1)
        ++mismatched;
      if (lit(l) && !lit(r)) {
        ++leftOnly;
        EXPECT_TRUE(a[0] > 8 && a[1] == 0 && a[2] == 0) << "left eye only, at " << x << "," << y;
      } else if (!lit(l) && lit(r)) {
        ++rightOnly;
        EXPECT_TRUE(a[0] == 0 && (a[1] > 8 || a[2] > 8)) << "right eye only, at " << x << "," << y;
      } else if (lit(l) && lit(r)) {
        ++both;
        EXPECT_TRUE(a[0] > 8 && a[1] > 8 && a[2] > 8) << "both eyes, at " << x << "," << y;
      }
    }
  }
  EXPECT_EQ(mismatched, 0) << "red is the left eye's, green and blue the right eye's";
  EXPECT_GT(leftOnly, 200) << "the left eye sees the sphere further right";
  EXPECT_GT(rightOnly, 200);
  EXPECT_GT(both, 2000);
  // The left-only crescent is on the right of the sphere.
  const auto m = ImageMeasures::of(*anaglyph, kBlack);
  double leftOnlyX = 0;
  int n = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      if (lit(pixel(*left, x, y)) && !lit(pixel(*right, x, y))) leftOnlyX += x, ++n;
  EXPECT_GT(leftOnlyX / n, m.centroid.x);
}

// Split modes: the frame's view squeezed into each half by default (OSG's default, what a 3D TV
// stretches back), or each half with its own aspect (splitOwnAspect).
TEST_F(StereoImage, SideBySideDrawsEachEyeInItsHalf) {
  const auto mono = ImageMeasures::of(*render(*scene, camera), kBlack);
  const double monoPixels = mono.coverage * kSize * kSize;
  const int half = kSize / 2;
  for (bool ownAspect : {false, true}) {
    SCOPED_TRACE(ownAspect ? "each half its own aspect" : "the frame's view squeezed");
    StereoSettings s = settings(StereoMode::SideBySide);
    s.splitOwnAspect = ownAspect;
    const auto frame = renderStereo(s);
    keep(*frame, ownAspect ? "stereo_side_by_side_own_aspect" : "stereo_side_by_side");
    const auto leftHalf = crop(*frame, 0, 0, half, kSize);
    const auto rightHalf = crop(*frame, half, 0, kSize - half, kSize);
    const auto l = ImageMeasures::of(*leftHalf, kBlack);
    const auto r = ImageMeasures::of(*rightHalf, kBlack);
    EXPECT_GT(l.coverage, 0.05);
    EXPECT_GT(r.coverage, 0.05);
    EXPECT_GT(l.centroid.x - r.centroid.x, 1.0) << "the near sphere: further right in the left eye";
    EXPECT_NEAR(l.centroid.y, r.centroid.y, 0.5);
    // Each half is that eye drawn alone into that half.
    const double aspect = ownAspect ? double(half) / kSize : 1.0;
    const auto leftAlone = renderEye(Eye::Left, s, glm::ivec4(0, 0, half, kSize), aspect);
    const auto rightAlone =
        renderEye(Eye::Right, s, glm::ivec4(half, 0, kSize - half, kSize), aspect);
    EXPECT_EQ(hes_test::differentFraction(*leftHalf, *crop(*leftAlone, 0, 0, half, kSize), 0), 0.0);
    EXPECT_EQ(hes_test::differentFraction(*rightHalf,
                                          *crop(*rightAlone, half, 0, kSize - half, kSize), 0),
              0.0);
    // Squeezed, the sphere is half as wide (half the pixels); with its own aspect, round.
    const double pixels = l.coverage * half * kSize;
    EXPECT_NEAR(pixels, (ownAspect ? 1.0 : 0.5) * monoPixels, 0.06 * monoPixels);
  }
}

TEST_F(StereoImage, OverUnderDrawsTheLeftEyeOnTop) {
  const int half = kSize / 2;
  for (bool ownAspect : {false, true}) {
    SCOPED_TRACE(ownAspect ? "each half its own aspect" : "the frame's view squeezed");
    StereoSettings s = settings(StereoMode::OverUnder);
    s.splitOwnAspect = ownAspect;
    const auto frame = renderStereo(s);
    keep(*frame, ownAspect ? "stereo_over_under_own_aspect" : "stereo_over_under");
    const auto top = crop(*frame, 0, 0, kSize, half);
    const auto bottom = crop(*frame, 0, half, kSize, kSize - half);
    const auto t = ImageMeasures::of(*top, kBlack);
    const auto b = ImageMeasures::of(*bottom, kBlack);
    EXPECT_GT(t.coverage, 0.02);
    EXPECT_GT(b.coverage, 0.02);
    EXPECT_GT(t.centroid.x - b.centroid.x, 2.0) << "top is the left eye";
    EXPECT_NEAR(t.centroid.y, b.centroid.y, 0.5);
    const double aspect = ownAspect ? double(kSize) / half : 1.0;
    const auto leftAlone =
        renderEye(Eye::Left, s, glm::ivec4(0, kSize - half, kSize, half), aspect);
    EXPECT_EQ(hes_test::differentFraction(*top, *crop(*leftAlone, 0, 0, kSize, half), 0), 0.0);
  }
}

TEST_F(StereoImage, InterlacedRowsAlternateBetweenTheEyesTheTopRowTheLeftEyes) {
  // The row mask takes the stencil that deferred shading needs: interlaced frames are shaded
  // forward, and so are the eyes they are compared with, to the last bit.
  renderer->settings.shading = hes::render::Shading::Forward;
  const StereoSettings s = settings(StereoMode::Interlaced);
  const auto left = renderEye(Eye::Left, s);
  const auto right = renderEye(Eye::Right, s);
  const auto frame = renderStereo(s);
  keep(*frame, "stereo_interlaced");
  int rowsWhereEyesDiffer = 0, wrongRows = 0;
  for (int y = 0; y < kSize; ++y) {
    const auto row = crop(*frame, 0, y, kSize, 1);
    const auto l = crop(*left, 0, y, kSize, 1);
    const auto r = crop(*right, 0, y, kSize, 1);
    if (hes_test::differentFraction(*l, *r, 0) > 0.0) ++rowsWhereEyesDiffer;
    const auto& expected = (y % 2 == 0) ? *l : *r;
    if (hes_test::differentFraction(*row, expected, 0) > 0.0) ++wrongRows;
  }
  EXPECT_GT(rowsWhereEyesDiffer, 40);
  EXPECT_EQ(wrongRows, 0) << "even rows from the top: left eye; odd: right eye";
}

TEST_F(StereoImage, QuadBufferOffscreenHasNoStereoVisualAndDrawsTheFallback) {
  target->bind();
  EXPECT_FALSE(StereoRenderer::quadBufferAvailable()) << "a framebuffer object has no BACK_RIGHT";
  StereoSettings s = settings(StereoMode::QuadBuffer);
  s.quadBufferFallback = StereoMode::SideBySide;
  EXPECT_EQ(StereoRenderer::effectiveMode(s, false), StereoMode::SideBySide);
  EXPECT_EQ(StereoRenderer::effectiveMode(s, true), StereoMode::QuadBuffer);
  const auto frame = renderStereo(s);
  EXPECT_EQ(stereo->lastMode(), StereoMode::SideBySide);
  const auto sideBySide = renderStereo(settings(StereoMode::SideBySide));
  EXPECT_EQ(hes_test::differentFraction(*frame, *sideBySide, 0), 0.0);
  s.quadBufferFallback = StereoMode::Anaglyph;
  EXPECT_EQ(hes_test::differentFraction(*renderStereo(s),
                                        *renderStereo(settings(StereoMode::Anaglyph)), 0),
            0.0);
}

}  // namespace
