#pragma once

#include <array>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "interact/InputEvent.h"
#include "interact/TrackballManipulator.h"
#include "pipeline/volume/Volume.h"
#include "seeds/IntensityHistogram.h"
#include "seeds/SliceLayout.h"
#include "seeds/SliceScene.h"
#include "sg/core/ref_ptr.h"

namespace hes::render {
class Renderer;
class TextOverlay;
}  // namespace hes::render

namespace hes::seeds {

// A bar over the panes while the pipeline runs: fraction 0..1 and a label such as
// "3/9 surface 40%  Esc cancels".
struct Progress {
  double fraction = 0.0;
  std::string label;
};

// Where the view starts. Thresholds left out: the middle fifth of the 1st-99th percentile range
// (lower at 40 %, upper at 60 % of it); window/level left out: the 1st-99th percentile range.
struct SeedPickingOptions {
  std::vector<glm::ivec3> seeds;
  std::optional<double> lower, upper;
  std::optional<double> window, level;
};

enum class SeedAction { None, Redraw, Run };

// The seed-picking view of the clinic flow: ITK-SNAP's four panes (axial, sagittal, coronal and a
// 3D pane with the three slices), three seeds placed by clicks, the threshold window tinted live.
//   left click (press and release within 3 px) on a slice: a seed there (at most three), and the
//                         other two slices move through it
//   left drag from within 8 px of a seed on the slice: moves it within the slice
//   right click on a seed: removes it; Backspace/Delete: removes the last
//   wheel, Page Up/Down over a slice: the next/previous slice
//   Shift+left or right drag on a slice: window (horizontal) and level (vertical)
//   r: window/level back to the 1st-99th percentile;  t: tint on/off
//   Left/Right: lower threshold down/up, Down/Up: upper threshold down/up, by 1 % of the
//                         intensity range (Shift: 10 %)
//   Enter: SeedAction::Run once ready(), else a message saying what is missing
//   mouse in the 3D pane: the trackball (space: home)
class SeedPickingView {
 public:
  static constexpr std::size_t kMaxSeeds = 3;
  static constexpr double kClickSlop = 3.0;   // pixels a click may move
  static constexpr double kGrabRadius = 8.0;  // pixels from a seed that grab it
  static constexpr int kNearSlices = 3;       // a seed this many slices away shows as a ring

  SeedPickingView(sg::ref_ptr<const pipeline::ImageVolume> volume, SeedPickingOptions options);
  ~SeedPickingView();
  SeedPickingView(const SeedPickingView&) = delete;
  SeedPickingView& operator=(const SeedPickingView&) = delete;

  // Window pixels with y down, as GLFW gives them.
  SeedAction handle(const interact::InputEvent& event);
  void resize(int width, int height);
  // Draws the four panes, the overlay and the progress bar into the bound framebuffer (cleared
  // first) of this size; `now` drives the 3D pane's trackball throw. Make the renderer's context
  // current.
  void draw(render::Renderer& renderer, render::TextOverlay& text, int width, int height,
            double now);

  const std::vector<glm::ivec3>& seeds() const { return seeds_; }
  double lower() const { return lower_; }
  double upper() const { return upper_; }
  double window() const { return window_; }
  double level() const { return level_; }
  bool tint() const { return tint_; }
  // Three seeds inside the volume and lower < upper; else `why` says what is missing.
  bool ready(std::string& why) const;
  // Voxels inside [lower, upper] over the whole volume, and their volume in ml.
  std::uint64_t voxelsInside() const;
  double millilitresInside() const;

  void setProgress(std::optional<Progress> progress);
  const std::optional<Progress>& progress() const { return progress_; }
  void setMessage(std::string message);
  const std::string& message() const { return message_; }

  const SliceLayout& layout() const { return layout_; }
  // Current slice index per axis: i of sagittal, j of coronal, k of axial.
  glm::ivec3 slices() const { return layout_.slices(); }
  const SliceScene& scene() const { return *scene_; }
  const IntensityHistogram& histogram() const { return histogram_; }
  const pipeline::ImageVolume& volume() const { return *volume_; }
  // The info panel as drawn (seeds, thresholds, voxels and ml inside, window/level, what is
  // missing); message() follows it, and the keys have a panel of their own.
  std::vector<std::string> infoLines() const;

 private:
  enum class Drag { None, Click, RightClick, Seed, WindowLevel, Trackball };

  SeedAction press(const interact::InputEvent& event);
  SeedAction release(const interact::InputEvent& event);
  SeedAction move(const interact::InputEvent& event);
  SeedAction key(const interact::InputEvent& event);
  SeedAction scrollSlice(SliceAxis axis, int step);
  SeedAction placeSeed(const SlicePick& pick);
  // The seed drawn on the pane's current slice nearest a pixel within kGrabRadius.
  std::optional<std::size_t> seedNear(SliceAxis axis, double x, double y) const;
  void moveSlicesThrough(const glm::ivec3& voxel, std::optional<SliceAxis> except);
  void moveThresholds(int which, int direction, bool coarse);
  void resetWindowLevel();
  interact::InputEvent to3dPane(const interact::InputEvent& event) const;
  void markAllDirty();
  void drawOverlay(render::TextOverlay& text);

  sg::ref_ptr<const pipeline::ImageVolume> volume_;
  IntensityHistogram histogram_;
  std::unique_ptr<SliceScene> scene_;
  SliceLayout layout_;
  interact::TrackballManipulator trackball_;
  bool trackballHomed_ = false;

  std::vector<glm::ivec3> seeds_;
  double lower_ = 0.0, upper_ = 0.0;
  double window_ = 1.0, level_ = 0.5;
  bool tint_ = true;
  std::array<bool, 3> paintDirty_{true, true, true};
  std::array<int, 3> placedSlice_{-1, -1, -1};

  Drag drag_ = Drag::None;
  SliceAxis dragAxis_ = SliceAxis::Axial;
  std::size_t dragSeed_ = 0;
  glm::dvec2 pressAt_{0.0};
  glm::dvec2 cursor_{0.0};
  double dragWindow_ = 1.0, dragLevel_ = 0.5;

  std::optional<Progress> progress_;
  std::string message_;
};

}  // namespace hes::seeds
