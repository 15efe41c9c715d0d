// The seed-picking view drawn offscreen (EGL surfaceless, Mesa llvmpipe): the four panes are not
// empty, voxels inside the threshold window are tinted and nothing is once the window holds no
// voxel (or the tint is off), the seeds' discs sit at pixelOf, the progress bar fills its
// fraction; and the same on a real MR series (../shared/data/chaos-mr-t2spir-1). The frames go
// to $HES_TEST_IMAGE_DIR or /tmp (hes-seeds-*.png) to be looked at.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "DicomSeriesReader.h"
#include "GlTestContext.h"
#include "SyntheticVolumes.h"
#include "hes_test/TestEnvironment.h"
#include "interact/Keys.h"
#include "seeds/SeedPickingView.h"

namespace {

using hes::seeds::kSliceAxes;
using hes::seeds::PixelRect;
using hes::seeds::SeedPickingOptions;
using hes::seeds::SeedPickingView;
using hes::seeds::SliceAxis;

glm::ivec3 at(const sg::Image& image, glm::dvec2 p) {
  const auto* px = const_cast<sg::Image&>(image).pixel<std::uint8_t>(int(p.x), int(p.y));
  return {px[0], px[1], px[2]};
}

bool tinted(glm::ivec3 c) {
  return c.r - c.g > 50 && c.r - c.b > 50;
}

std::size_t count(const sg::Image& image, const PixelRect& r, bool (*test)(glm::ivec3)) {
  std::size_t n = 0;
  for (int y = int(r.topLeft.y); y < int(r.topLeft.y + r.size.y); ++y)
    for (int x = int(r.topLeft.x); x < int(r.topLeft.x + r.size.x); ++x)
      n += test(at(image, {x, y})) ? 1 : 0;
  return n;
}

class SeedPickingRenderTest : public hes_test::GlTestContext {
 protected:
  static constexpr int kWidth = 960;
  static constexpr int kHeight = 720;

  sg::ref_ptr<sg::Image> draw(SeedPickingView& view, int width = kWidth, int height = kHeight) {
    if (!target || target->width() != width || target->height() != height)
      makeTarget(width, height);
    target->bind();
    view.draw(*renderer, *text, width, height, 0.0);
    renderer->finish();
    for (auto& w : renderer->takeWarnings())
      ADD_FAILURE() << w;
    return target->readImage();
  }
};

const glm::ivec3 kSeed1(20, 18, 11), kSeed2(14, 18, 11), kSeed3(26, 20, 13);

TEST_F(SeedPickingRenderTest, PanesTintSeedsAndProgressShow) {
  auto volume = hes_test::seedTestVolume({41, 37, 23}, {1.0, 1.0, 2.5});
  SeedPickingView view(volume, {{kSeed1, kSeed2, kSeed3}, 150.0, 250.0, {}, {}});
  auto frame = draw(view);
  const std::string path = keep(*frame, "hes-seeds-synthetic");
  std::cout << "frame: " << path << "\n";
  const auto& layout = view.layout();

  // No pane is empty.
  for (SliceAxis axis : kSliceAxes) {
    const PixelRect image = layout.imageRect(axis);
    const std::size_t lit = count(*frame, image, [](glm::ivec3 c) { return c.r + c.g + c.b > 60; });
    EXPECT_GT(double(lit), 0.3 * image.size.x * image.size.y) << sliceAxisName(axis);
  }
  const PixelRect pane3d = layout.paneRect3d();
  const std::size_t lit3d =
      count(*frame, pane3d, [](glm::ivec3 c) { return c.r + c.g + c.b > 90; });
  EXPECT_GT(double(lit3d), 0.1 * pane3d.size.x * pane3d.size.y);
  EXPECT_GT(count(*frame, pane3d, tinted), 100u);

  // Inside the window tinted, outside not.
  const glm::ivec3 inside(10, 14, 11), background(2, 2, 11), ball(20, 16, 11);
  EXPECT_TRUE(tinted(at(*frame, layout.pixelOf(SliceAxis::Axial, inside))));
  const glm::ivec3 bg = at(*frame, layout.pixelOf(SliceAxis::Axial, background));
  EXPECT_LT(std::abs(bg.r - bg.g) + std::abs(bg.g - bg.b), 6);
  const glm::ivec3 bright = at(*frame, layout.pixelOf(SliceAxis::Axial, ball));
  EXPECT_FALSE(tinted(bright));
  EXPECT_GT(bright.g, 150);
  for (SliceAxis axis : kSliceAxes)
    EXPECT_GT(count(*frame, layout.imageRect(axis), tinted), 50u) << sliceAxisName(axis);

  // Seed discs where pixelOf says, in their colours; the third, two slices away, a ring.
  const glm::ivec3 yellow = at(*frame, layout.pixelOf(SliceAxis::Axial, kSeed1));
  EXPECT_GT(yellow.r, 200);
  EXPECT_GT(yellow.g, 200);
  EXPECT_LT(yellow.b, 100);
  const glm::ivec3 cyan = at(*frame, layout.pixelOf(SliceAxis::Axial, kSeed2));
  EXPECT_LT(cyan.r, 100);
  EXPECT_GT(cyan.g, 200);
  EXPECT_GT(cyan.b, 200);
  for (SliceAxis axis : {SliceAxis::Coronal, SliceAxis::Sagittal}) {
    const glm::ivec3 c = at(*frame, layout.pixelOf(axis, kSeed1));
    EXPECT_GT(c.r, 200) << sliceAxisName(axis);
    EXPECT_LT(c.b, 100) << sliceAxisName(axis);
  }
  const glm::dvec2 ring = layout.pixelOf(SliceAxis::Axial, kSeed3);
  EXPECT_FALSE(at(*frame, ring) == glm::ivec3(255, 77, 255));
  const glm::ivec3 edge = at(*frame, ring + glm::dvec2(SeedPickingView::kGrabRadius - 2.5, 0.0));
  EXPECT_GT(edge.r - edge.g, 40);  // magenta blended over the slice
  EXPECT_GT(edge.b - edge.g, 40);

  // The tint off: nothing tinted.
  view.handle(hes::interact::InputEvent::keyPress('T', 1.0));
  auto untinted = draw(view);
  for (SliceAxis axis : kSliceAxes)
    EXPECT_EQ(count(*untinted, layout.imageRect(axis), tinted), 0u) << sliceAxisName(axis);

  // The progress bar: filled for its fraction of the width.
  view.setProgress(hes::seeds::Progress{0.4, "3/9 surface 40%  Esc cancels"});
  auto progress = draw(view);
  keep(*progress, "hes-seeds-progress");
  int green = 0, row = -1;
  for (int y = kHeight / 2 - 20; y < kHeight / 2 + 20 && row < 0; ++y) {
    int n = 0;
    for (int x = 0; x < kWidth; ++x) {
      const glm::ivec3 c = at(*progress, {x, y});
      n += c.g - c.r > 80 && c.g - c.b > 60;
    }
    if (n > 0) {
      row = y;
      green = n;
    }
  }
  ASSERT_GE(row, 0) << "no progress bar";
  EXPECT_NEAR(green, 0.4 * 576.0, 3.0);
}

TEST_F(SeedPickingRenderTest, NothingIsTintedWhenTheWindowHoldsNoVoxel) {
  auto volume = hes_test::seedTestVolume({41, 37, 23}, {1.0, 1.0, 2.5});
  SeedPickingView none(volume, {{}, 1000.0, 2000.0, {}, {}});
  EXPECT_EQ(none.voxelsInside(), 0u);
  auto frame = draw(none, 801, 599);
  keep(*frame, "hes-seeds-no-tint");
  const PixelRect all{glm::dvec2(0.0), glm::dvec2(801, 599)};
  EXPECT_EQ(count(*frame, all, tinted), 0u);
  // Same volume, a window holding the ellipsoid: tinted pixels in all four panes.
  SeedPickingView some(volume, {{}, 150.0, 250.0, {}, {}});
  auto tintedFrame = draw(some, 801, 599);
  for (SliceAxis axis : kSliceAxes)
    EXPECT_GT(count(*tintedFrame, some.layout().imageRect(axis), tinted), 50u);
  EXPECT_GT(count(*tintedFrame, some.layout().paneRect3d(), tinted), 50u);
}

TEST_F(SeedPickingRenderTest, ARealMrSeriesWithTheCaseSeedsAndWindow) {
  const auto folder = hes_test::sharedData() / "chaos-mr-t2spir-1";
  if (!std::filesystem::exists(folder / "case.json")) GTEST_SKIP() << "no " << folder;
  std::ifstream in(folder / "case.json");
  const nlohmann::json c = nlohmann::json::parse(in);
  auto read = hes::pipeline::readDicomSeries(folder / "dicom");
  ASSERT_TRUE(read.ok()) << (read.error ? read.error->format() : "no volume");
  SeedPickingOptions options;
  for (const auto& s : c["seeds_ijk"])
    options.seeds.push_back({int(s[0]), int(s[1]), int(s[2])});
  options.lower = c["lower"].get<double>();
  options.upper = c["upper"].get<double>();
  SeedPickingView view(read.volume, options);
  const glm::dmat3& d = read.volume->geometry.direction;
  std::cout << "direction columns: (" << d[0].x << " " << d[0].y << " " << d[0].z << ") (" << d[1].x
            << " " << d[1].y << " " << d[1].z << ") (" << d[2].x << " " << d[2].y << " " << d[2].z
            << ")\n";
  EXPECT_EQ(view.volume().geometry.dims, glm::ivec3(c["dims"][0], c["dims"][1], c["dims"][2]));
  auto frame = draw(view, 1280, 960);
  std::cout << "frame: " << keep(*frame, "hes-seeds-chaos") << "\n";
  std::string why;
  EXPECT_TRUE(view.ready(why)) << why;
  const glm::ivec3 first = options.seeds[0];
  EXPECT_EQ(view.slices(), first);
  for (SliceAxis axis : kSliceAxes) {
    const glm::ivec3 y = at(*frame, view.layout().pixelOf(axis, first));
    EXPECT_GT(y.r, 200) << sliceAxisName(axis);
    EXPECT_GT(y.g, 200) << sliceAxisName(axis);
    EXPECT_LT(y.b, 100) << sliceAxisName(axis);
  }
  std::uint64_t brute = 0;
  for (float v : read.volume->voxels)
    brute += v >= *options.lower && v <= *options.upper;
  EXPECT_EQ(view.voxelsInside(), brute);
  for (SliceAxis axis : kSliceAxes)
    EXPECT_GT(count(*frame, view.layout().imageRect(axis), tinted), 200u) << sliceAxisName(axis);

  // hes-view's font for this height (a 24 px one) on a smaller window: the text wraps to fit.
  auto big = hes::render::TextOverlay::create(24);
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<hes::render::TextOverlay>>(big));
  text = std::move(std::get<0>(big));
  auto small = draw(view, 1024, 768);
  std::cout << "frame: " << keep(*small, "hes-seeds-chaos-24px") << "\n";
  const glm::ivec3 y = at(*small, view.layout().pixelOf(SliceAxis::Axial, first));
  EXPECT_GT(y.g, 200);
  EXPECT_LT(y.b, 100);
}

}  // namespace
