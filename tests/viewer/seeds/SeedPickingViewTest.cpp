// The seed-picking controller driven by synthetic input, as hes-view's window would send it:
// seeds placed by clicks at pixelOf of known voxels after scrolling the axial pane to their slice
// with the wheel, moved by a drag, removed by a right click and by Backspace; the thresholds and
// window/level by keys and drags; Enter refused until ready.

#include <gtest/gtest.h>

#include "SyntheticVolumes.h"
#include "interact/Keys.h"
#include "seeds/SeedPickingView.h"

namespace {

using hes::interact::InputEvent;
using hes::interact::MouseButton;
using hes::seeds::SeedAction;
using hes::seeds::SeedPickingOptions;
using hes::seeds::SeedPickingView;
using hes::seeds::SliceAxis;
namespace key = hes::interact::key;
namespace mod = hes::interact::mod;

constexpr int kWidth = 901;
constexpr int kHeight = 703;

class SeedPickingViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    volume = hes_test::seedTestVolume({21, 17, 11}, {0.9, 1.1, 2.5});
    make({});
  }
  void make(SeedPickingOptions options) {
    view = std::make_unique<SeedPickingView>(volume, std::move(options));
    view->handle(InputEvent::resize(kWidth, kHeight, t));
  }
  glm::dvec2 paneCentre(SliceAxis axis) const {
    const auto r = view->layout().paneRect(axis);
    return r.topLeft + 0.5 * r.size;
  }
  // Wheel over the pane until its slice is `slice`.
  void scrollTo(SliceAxis axis, int slice) {
    const glm::dvec2 c = paneCentre(axis);
    view->handle(InputEvent::mouseMove(c.x, c.y, t += 0.01));
    const int n = hes::seeds::normalIndexAxis(axis);
    for (int guard = 0; view->slices()[n] != slice && guard < 100; ++guard)
      view->handle(InputEvent::scroll(0.0, view->slices()[n] < slice ? 1.0 : -1.0, t += 0.01));
    ASSERT_EQ(view->slices()[n], slice);
  }
  SeedAction click(glm::dvec2 at, MouseButton button = MouseButton::Left, double jitter = 0.0) {
    view->handle(InputEvent::mouseMove(at.x, at.y, t += 0.01));
    view->handle(InputEvent::buttonPress(button, at.x, at.y, t += 0.01));
    view->handle(InputEvent::mouseMove(at.x + jitter, at.y, t += 0.01));
    return view->handle(InputEvent::buttonRelease(button, at.x + jitter, at.y, t += 0.01));
  }
  void placeOnAxial(const glm::ivec3& seed) {
    scrollTo(SliceAxis::Axial, seed.z);
    EXPECT_EQ(click(view->layout().pixelOf(SliceAxis::Axial, seed)), SeedAction::Redraw);
  }
  SeedAction press(int k, int mods = 0) {
    return view->handle(InputEvent::keyPress(k, t += 0.01, mods));
  }

  sg::ref_ptr<hes::pipeline::ImageVolume> volume;
  std::unique_ptr<SeedPickingView> view;
  double t = 0.0;
};

const glm::ivec3 kA(4, 5, 2), kB(12, 9, 6), kC(16, 11, 8);

TEST_F(SeedPickingViewTest, StartsInTheMiddleWithDocumentedDefaults) {
  EXPECT_EQ(view->slices(), glm::ivec3(10, 8, 5));
  EXPECT_TRUE(view->seeds().empty());
  const auto& h = view->histogram();
  const double p1 = h.percentile(1), p99 = h.percentile(99);
  EXPECT_DOUBLE_EQ(view->lower(), p1 + 0.4 * (p99 - p1));
  EXPECT_DOUBLE_EQ(view->upper(), p1 + 0.6 * (p99 - p1));
  EXPECT_DOUBLE_EQ(view->window(), p99 - p1);
  EXPECT_DOUBLE_EQ(view->level(), 0.5 * (p1 + p99));
  EXPECT_TRUE(view->tint());

  make({{kB, kA}, 150.0, 250.0, 400.0, 100.0});
  EXPECT_EQ(view->slices(), kB);  // through the first seed
  EXPECT_EQ(view->lower(), 150.0);
  EXPECT_EQ(view->upper(), 250.0);
  EXPECT_EQ(view->window(), 400.0);
  EXPECT_EQ(view->level(), 100.0);
}

TEST_F(SeedPickingViewTest, ClicksPlaceThreeSeedsAndMoveTheOtherSlicesThroughThem) {
  std::string why;
  EXPECT_FALSE(view->ready(why));
  EXPECT_NE(why.find("3 more seeds"), std::string::npos) << why;
  EXPECT_EQ(press(key::Enter), SeedAction::Redraw);
  EXPECT_NE(view->message().find("seed"), std::string::npos);

  placeOnAxial(kA);
  ASSERT_EQ(view->seeds().size(), 1u);
  EXPECT_EQ(view->seeds()[0], kA);
  EXPECT_EQ(view->slices(), kA);
  placeOnAxial(kB);
  // A click that wobbles within 3 px still counts.
  scrollTo(SliceAxis::Axial, kC.z);
  EXPECT_EQ(click(view->layout().pixelOf(SliceAxis::Axial, kC), MouseButton::Left, 2.5),
            SeedAction::Redraw);
  ASSERT_EQ(view->seeds(), (std::vector<glm::ivec3>{kA, kB, kC}));
  EXPECT_EQ(view->slices(), kC);
  EXPECT_TRUE(view->ready(why)) << why;
  EXPECT_EQ(press(key::Enter), SeedAction::Run);

  // A fourth click says so and changes nothing.
  click(view->layout().pixelOf(SliceAxis::Axial, glm::ivec3(3, 3, kC.z)));
  EXPECT_EQ(view->seeds().size(), 3u);
  EXPECT_NE(view->message().find("three seeds"), std::string::npos) << view->message();
}

TEST_F(SeedPickingViewTest, SeedsArePlacedOnCoronalAndSagittalPanesToo) {
  scrollTo(SliceAxis::Coronal, 3);
  const glm::ivec3 onCoronal(7, 3, 9);
  click(view->layout().pixelOf(SliceAxis::Coronal, onCoronal));
  ASSERT_EQ(view->seeds().size(), 1u);
  EXPECT_EQ(view->seeds()[0], onCoronal);
  EXPECT_EQ(view->slices(), onCoronal);
  scrollTo(SliceAxis::Sagittal, 15);
  const glm::ivec3 onSagittal(15, 12, 1);
  click(view->layout().pixelOf(SliceAxis::Sagittal, onSagittal));
  ASSERT_EQ(view->seeds().size(), 2u);
  EXPECT_EQ(view->seeds()[1], onSagittal);
}

TEST_F(SeedPickingViewTest, DragsMoveASeedWithinItsSliceAndOthersDoNothing) {
  placeOnAxial(kA);
  placeOnAxial(kB);
  const glm::dvec2 from = view->layout().pixelOf(SliceAxis::Axial, kB);
  const glm::ivec3 to(kB.x + 3, kB.y - 2, kB.z);
  const glm::dvec2 target = view->layout().pixelOf(SliceAxis::Axial, to);
  // Grab 5 px off the seed's centre.
  view->handle(InputEvent::mouseMove(from.x + 5, from.y, t += 0.01));
  view->handle(InputEvent::buttonPress(MouseButton::Left, from.x + 5, from.y, t += 0.01));
  view->handle(InputEvent::mouseMove((from.x + target.x) / 2, (from.y + target.y) / 2, t += 0.01));
  EXPECT_EQ(view->handle(InputEvent::mouseMove(target.x, target.y, t += 0.01)), SeedAction::Redraw);
  view->handle(InputEvent::buttonRelease(MouseButton::Left, target.x, target.y, t += 0.01));
  ASSERT_EQ(view->seeds().size(), 2u);
  EXPECT_EQ(view->seeds()[1], to);
  EXPECT_EQ(view->seeds()[0], kA);

  // A drag over empty voxels places nothing.
  const glm::dvec2 empty = view->layout().pixelOf(SliceAxis::Axial, glm::ivec3(18, 2, kB.z));
  view->handle(InputEvent::buttonPress(MouseButton::Left, empty.x, empty.y, t += 0.01));
  view->handle(InputEvent::mouseMove(empty.x - 20, empty.y, t += 0.01));
  view->handle(InputEvent::buttonRelease(MouseButton::Left, empty.x - 20, empty.y, t += 0.01));
  EXPECT_EQ(view->seeds().size(), 2u);
}

TEST_F(SeedPickingViewTest, RightClickAndBackspaceRemoveSeeds) {
  placeOnAxial(kA);
  placeOnAxial(kB);
  placeOnAxial(kC);
  // A right click away from any seed on this slice removes nothing.
  click(view->layout().pixelOf(SliceAxis::Axial, glm::ivec3(2, 14, kC.z)), MouseButton::Right);
  EXPECT_EQ(view->seeds().size(), 3u);
  scrollTo(SliceAxis::Axial, kB.z);
  EXPECT_EQ(click(view->layout().pixelOf(SliceAxis::Axial, kB) + glm::dvec2(3.0, -2.0),
                  MouseButton::Right),
            SeedAction::Redraw);
  EXPECT_EQ(view->seeds(), (std::vector<glm::ivec3>{kA, kC}));
  std::string why;
  EXPECT_FALSE(view->ready(why));
  EXPECT_EQ(press(key::Backspace), SeedAction::Redraw);
  EXPECT_EQ(view->seeds(), (std::vector<glm::ivec3>{kA}));
  EXPECT_EQ(press(key::Delete), SeedAction::Redraw);
  EXPECT_TRUE(view->seeds().empty());
  EXPECT_EQ(press(key::Delete), SeedAction::None);
}

TEST_F(SeedPickingViewTest, WheelAndPageKeysScrollThePaneUnderTheCursor) {
  const glm::ivec3 start = view->slices();
  const glm::dvec2 sagittal = paneCentre(SliceAxis::Sagittal);
  view->handle(InputEvent::mouseMove(sagittal.x, sagittal.y, t += 0.01));
  EXPECT_EQ(view->handle(InputEvent::scroll(0, 1, t += 0.01)), SeedAction::Redraw);
  EXPECT_EQ(view->slices(), start + glm::ivec3(1, 0, 0));
  const glm::dvec2 coronal = paneCentre(SliceAxis::Coronal);
  view->handle(InputEvent::mouseMove(coronal.x, coronal.y, t += 0.01));
  press(key::PageDown);
  press(key::PageDown);
  EXPECT_EQ(view->slices(), start + glm::ivec3(1, -2, 0));
  press(key::PageUp);
  EXPECT_EQ(view->slices(), start + glm::ivec3(1, -1, 0));
  // The last slice stops the wheel.
  scrollTo(SliceAxis::Axial, 10);
  EXPECT_EQ(view->handle(InputEvent::scroll(0, 1, t += 0.01)), SeedAction::None);
  EXPECT_EQ(view->slices().z, 10);
}

TEST_F(SeedPickingViewTest, ArrowKeysMoveTheThresholdsAndEnterWaitsForLowerBelowUpper) {
  make({{kA, kB, kC}, 200.0, 260.0, std::nullopt, std::nullopt});
  const double range = view->histogram().maximum() - view->histogram().minimum();
  EXPECT_EQ(range, 390.0);
  press(key::Right);
  EXPECT_DOUBLE_EQ(view->lower(), 200.0 + 0.01 * range);
  press(key::Left, mod::Shift);
  EXPECT_DOUBLE_EQ(view->lower(), 200.0 + 0.01 * range - 0.1 * range);
  press(key::Up);
  EXPECT_DOUBLE_EQ(view->upper(), 260.0 + 0.01 * range);
  press(key::Down, mod::Shift);
  EXPECT_DOUBLE_EQ(view->upper(), 260.0 + 0.01 * range - 0.1 * range);
  EXPECT_EQ(view->voxelsInside(), view->histogram().countInside(view->lower(), view->upper()));
  // Lower pushed up to upper: not ready.
  for (int n = 0; n < 5; ++n)
    press(key::Right, mod::Shift);
  EXPECT_EQ(view->lower(), view->upper());
  std::string why;
  EXPECT_FALSE(view->ready(why));
  EXPECT_NE(why.find("lower"), std::string::npos);
  EXPECT_EQ(press(key::Enter), SeedAction::Redraw);
  EXPECT_NE(view->message().find("lower"), std::string::npos);
  press(key::Up);
  EXPECT_EQ(press(key::Enter), SeedAction::Run);
}

TEST_F(SeedPickingViewTest, ClicksFollowTheLayoutAfterAResize) {
  view->handle(InputEvent::resize(517, 1203, t += 0.01));
  EXPECT_EQ(view->layout().windowSize(), glm::ivec2(517, 1203));
  placeOnAxial(kB);
  ASSERT_EQ(view->seeds().size(), 1u);
  EXPECT_EQ(view->seeds()[0], kB);
  // The old layout's pixel of kC now lies elsewhere: the view follows the new one.
  scrollTo(SliceAxis::Coronal, kC.y);
  click(view->layout().pixelOf(SliceAxis::Coronal, kC));
  ASSERT_EQ(view->seeds().size(), 2u);
  EXPECT_EQ(view->seeds()[1], kC);
}

TEST_F(SeedPickingViewTest, SeedsOutsideTheVolumeAreNotReady) {
  make({{kA, kB, glm::ivec3(30, 0, 0)}, std::nullopt, std::nullopt, std::nullopt, std::nullopt});
  std::string why;
  EXPECT_FALSE(view->ready(why));
  EXPECT_NE(why.find("outside"), std::string::npos) << why;
}

TEST_F(SeedPickingViewTest, DragsSetWindowAndLevelAndRResetsThem) {
  const double window = view->window(), level = view->level();
  const glm::dvec2 c = paneCentre(SliceAxis::Axial);
  view->handle(InputEvent::buttonPress(MouseButton::Left, c.x, c.y, t += 0.01, mod::Shift));
  view->handle(InputEvent::mouseMove(c.x + 40, c.y - 30, t += 0.01, mod::Shift));
  view->handle(InputEvent::buttonRelease(MouseButton::Left, c.x + 40, c.y - 30, t += 0.01));
  EXPECT_GT(view->window(), window);
  EXPECT_GT(view->level(), level);
  EXPECT_TRUE(view->seeds().empty());  // no seed from a shift-drag
  press('R');
  EXPECT_EQ(view->window(), window);
  EXPECT_EQ(view->level(), level);
  // A right drag sets them too, and leaves seeds alone.
  view->handle(InputEvent::buttonPress(MouseButton::Right, c.x, c.y, t += 0.01));
  view->handle(InputEvent::mouseMove(c.x - 30, c.y + 10, t += 0.01));
  view->handle(InputEvent::buttonRelease(MouseButton::Right, c.x - 30, c.y + 10, t += 0.01));
  EXPECT_LT(view->window(), window);
  EXPECT_LT(view->level(), level);
  press('T');
  EXPECT_FALSE(view->tint());
  press('T');
  EXPECT_TRUE(view->tint());
}

TEST_F(SeedPickingViewTest, TheThreeDPaneTurnsWithTheTrackballAndPlacesNoSeeds) {
  const auto r = view->layout().paneRect3d();
  const glm::dvec2 c = r.topLeft + 0.5 * r.size;
  view->handle(InputEvent::buttonPress(MouseButton::Left, c.x, c.y, t += 0.01));
  EXPECT_EQ(view->handle(InputEvent::mouseMove(c.x + 50, c.y + 10, t += 0.01)), SeedAction::Redraw);
  view->handle(InputEvent::buttonRelease(MouseButton::Left, c.x + 50, c.y + 10, t += 0.01));
  EXPECT_TRUE(view->seeds().empty());
  EXPECT_EQ(view->slices(), glm::ivec3(10, 8, 5));
}

TEST_F(SeedPickingViewTest, InfoTextListsSeedsThresholdsAndTheCountInside) {
  make({{kA}, 200.0, 260.0, std::nullopt, std::nullopt});
  const auto lines = view->infoLines();
  std::string all;
  for (const auto& l : lines)
    all += l + "\n";
  EXPECT_NE(all.find("1 (4,5,2) 2 - 3 -"), std::string::npos) << all;
  EXPECT_NE(all.find("lower 200"), std::string::npos) << all;
  EXPECT_NE(all.find("upper 260"), std::string::npos) << all;
  std::uint64_t brute = 0;
  for (float v : volume->voxels)
    brute += v >= 200.0f && v <= 260.0f;
  EXPECT_EQ(view->voxelsInside(), brute);
  EXPECT_NE(all.find(std::to_string(brute) + " voxels"), std::string::npos) << all;
  EXPECT_NEAR(view->millilitresInside(), double(brute) * 0.9 * 1.1 * 2.5 / 1000.0, 1e-9);
}

}  // namespace
