#include "seeds/SeedPickingView.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "interact/Keys.h"
#include "render/Renderer.h"
#include "render/TextOverlay.h"
#include "render/ViewCamera.h"

namespace hes::seeds {
namespace {

namespace key = interact::key;
using interact::InputEvent;
using interact::MouseButton;
using render::ScreenBox;

constexpr int kKeypadEnter = 335;  // GLFW_KEY_KP_ENTER
constexpr glm::vec4 kBackground(0.0f, 0.0f, 0.0f, 1.0f);
constexpr glm::vec4 kBackground3d(0.07f, 0.07f, 0.1f, 1.0f);
constexpr glm::vec4 kSeparator(0.35f, 0.35f, 0.4f, 1.0f);
constexpr glm::vec4 kCrosshair(0.25f, 0.6f, 1.0f, 0.75f);
constexpr glm::vec4 kLabel(0.9f, 0.9f, 0.6f, 1.0f);
constexpr glm::vec4 kLetter(0.6f, 0.85f, 1.0f, 1.0f);
constexpr double kSeedRadius = 6.5;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

std::string voxelText(const glm::ivec3& v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

char oppositeLetter(char c) {
  switch (c) {
    case 'L':
      return 'R';
    case 'R':
      return 'L';
    case 'A':
      return 'P';
    case 'P':
      return 'A';
    case 'S':
      return 'I';
    default:
      return 'S';
  }
}

// A filled disc (inner = 0) or a ring as one-pixel rows of rectangles.
void addDisc(render::TextOverlay& text, glm::dvec2 centre, double outer, double inner,
             glm::vec4 colour) {
  const int top = int(std::floor(centre.y - outer));
  const int bottom = int(std::ceil(centre.y + outer));
  for (int row = top; row < bottom; ++row) {
    const double dy = double(row) + 0.5 - centre.y;
    if (std::abs(dy) > outer) continue;
    const double ho = std::sqrt(outer * outer - dy * dy);
    const double hi = std::abs(dy) < inner ? std::sqrt(inner * inner - dy * dy) : 0.0;
    auto span = [&](double from, double to) {
      const double l = std::round(from);
      const double r = std::round(to);
      if (r > l)
        text.addRect({glm::vec2(float(l), float(row)), glm::vec2(float(r - l), 1.0f)}, colour);
    };
    if (hi <= 0.0) {
      span(centre.x - ho, centre.x + ho);
    } else {
      span(centre.x - ho, centre.x - hi);
      span(centre.x + hi, centre.x + ho);
    }
  }
}

// Lines broken at spaces so that each fits `width` pixels (a big font on a small pane); a word
// longer than the width stays whole.
std::vector<std::string> wrapped(const render::TextOverlay& text,
                                 const std::vector<std::string>& lines, float width) {
  std::vector<std::string> out;
  for (const std::string& line : lines) {
    std::string rest = line;
    while (text.measure(rest).x > width) {
      std::size_t cut = std::string::npos;
      for (std::size_t at = rest.find(' '); at != std::string::npos; at = rest.find(' ', at + 1)) {
        if (text.measure(rest.substr(0, at)).x > width) break;
        cut = at;
      }
      if (cut == std::string::npos || cut == 0) break;
      out.push_back(rest.substr(0, cut));
      const std::size_t next = rest.find_first_not_of(' ', cut);
      rest = next == std::string::npos ? std::string() : "  " + rest.substr(next);
    }
    if (!rest.empty()) out.push_back(rest);
  }
  return out;
}

}  // namespace

SeedPickingView::SeedPickingView(sg::ref_ptr<const pipeline::ImageVolume> volume,
                                 SeedPickingOptions options)
    : volume_(std::move(volume)),
      histogram_(*volume_),
      scene_(std::make_unique<SliceScene>(volume_->geometry)) {
  seeds_ = std::move(options.seeds);
  if (seeds_.size() > kMaxSeeds) {
    seeds_.resize(kMaxSeeds);
    message_ = "only the first three seeds are kept";
  }
  const double p1 = histogram_.percentile(1.0);
  double p99 = histogram_.percentile(99.0);
  if (!(p99 > p1)) p99 = p1 + 1.0;
  lower_ = options.lower.value_or(p1 + 0.4 * (p99 - p1));
  upper_ = options.upper.value_or(p1 + 0.6 * (p99 - p1));
  if (options.lower && !options.upper && upper_ <= lower_) upper_ = lower_ + 0.2 * (p99 - p1);
  if (options.upper && !options.lower && lower_ >= upper_) lower_ = upper_ - 0.2 * (p99 - p1);
  resetWindowLevel();
  if (options.window && *options.window > 0.0) window_ = *options.window;
  if (options.level) level_ = *options.level;
  glm::ivec3 slices = volume_->geometry.dims / 2;
  if (!seeds_.empty() && volume_->geometry.contains(seeds_.front())) slices = seeds_.front();
  layout_ = SliceLayout(volume_->geometry, slices, 1024, 768);
  resize(1024, 768);
}

SeedPickingView::~SeedPickingView() = default;

void SeedPickingView::resize(int width, int height) {
  layout_.resize(width, height);
  const PixelRect pane = layout_.paneRect3d();
  trackball_.setViewport(int(pane.size.x), int(pane.size.y));
  if (!trackballHomed_) {
    trackball_.home(scene_->volumeBound(), pane.size.x / pane.size.y);
    // An oblique view from the patient's front right and above, superior up.
    const glm::dvec3 centre = trackball_.center();
    const glm::dvec3 from = glm::normalize(glm::dvec3(-0.55, -1.0, 0.45));
    trackball_.setLookAt(centre + trackball_.distance() * from, centre, glm::dvec3(0, 0, 1));
    trackballHomed_ = true;
  }
}

void SeedPickingView::markAllDirty() {
  paintDirty_ = {true, true, true};
}

bool SeedPickingView::ready(std::string& why) const {
  if (seeds_.size() < kMaxSeeds) {
    const std::size_t missing = kMaxSeeds - seeds_.size();
    why = "place " + std::to_string(missing) + " more seed" + (missing > 1 ? "s" : "") +
          " (click on a slice)";
    return false;
  }
  for (std::size_t n = 0; n < seeds_.size(); ++n) {
    if (!volume_->geometry.contains(seeds_[n])) {
      why = "seed " + std::to_string(n + 1) + " " + voxelText(seeds_[n]) + " is outside the volume";
      return false;
    }
  }
  if (!(lower_ < upper_)) {
    why = "the lower threshold must be below the upper one";
    return false;
  }
  why.clear();
  return true;
}

std::uint64_t SeedPickingView::voxelsInside() const {
  return histogram_.countInside(lower_, upper_);
}

double SeedPickingView::millilitresInside() const {
  const glm::dvec3& s = volume_->geometry.spacing;
  return double(voxelsInside()) * std::abs(s.x * s.y * s.z) / 1000.0;
}

void SeedPickingView::setProgress(std::optional<Progress> progress) {
  progress_ = std::move(progress);
}

void SeedPickingView::setMessage(std::string message) {
  message_ = std::move(message);
}

SeedAction SeedPickingView::handle(const InputEvent& event) {
  switch (event.type) {
    case InputEvent::Type::Resize:
      resize(event.width, event.height);
      return SeedAction::Redraw;
    case InputEvent::Type::MouseMove:
      cursor_ = {event.x, event.y};
      return move(event);
    case InputEvent::Type::ButtonPress:
      cursor_ = {event.x, event.y};
      return press(event);
    case InputEvent::Type::ButtonRelease:
      cursor_ = {event.x, event.y};
      return release(event);
    case InputEvent::Type::Scroll: {
      if (event.scrollY == 0.0) return SeedAction::None;
      if (layout_.in3dPane(cursor_.x, cursor_.y)) {
        InputEvent e = event;
        e.x = cursor_.x;
        e.y = cursor_.y;
        return trackball_.handle(to3dPane(e)) ? SeedAction::Redraw : SeedAction::None;
      }
      if (auto axis = layout_.paneAt(cursor_.x, cursor_.y))
        return scrollSlice(*axis, event.scrollY > 0.0 ? 1 : -1);
      return SeedAction::None;
    }
    case InputEvent::Type::KeyPress:
    case InputEvent::Type::KeyRepeat:
      return key(event);
    case InputEvent::Type::KeyRelease:
      return SeedAction::None;
  }
  return SeedAction::None;
}

InputEvent SeedPickingView::to3dPane(const InputEvent& event) const {
  InputEvent e = event;
  const PixelRect pane = layout_.paneRect3d();
  e.x -= pane.topLeft.x;
  e.y -= pane.topLeft.y;
  return e;
}

SeedAction SeedPickingView::press(const InputEvent& event) {
  if (drag_ != Drag::None) {
    if (drag_ == Drag::Trackball) trackball_.handle(to3dPane(event));
    return SeedAction::None;
  }
  pressAt_ = {event.x, event.y};
  if (layout_.in3dPane(event.x, event.y)) {
    drag_ = Drag::Trackball;
    trackball_.handle(to3dPane(event));
    return SeedAction::Redraw;
  }
  const std::optional<SliceAxis> axis = layout_.paneAt(event.x, event.y);
  if (!axis) return SeedAction::None;
  dragAxis_ = *axis;
  dragWindow_ = window_;
  dragLevel_ = level_;
  if (event.button == MouseButton::Left) {
    if (event.mods & interact::mod::Shift) {
      drag_ = Drag::WindowLevel;
    } else if (auto seed = seedNear(*axis, event.x, event.y)) {
      drag_ = Drag::Seed;
      dragSeed_ = *seed;
    } else {
      drag_ = Drag::Click;
    }
  } else if (event.button == MouseButton::Right) {
    drag_ = Drag::RightClick;
  }
  return SeedAction::None;
}

SeedAction SeedPickingView::move(const InputEvent& event) {
  const double moved = glm::length(glm::dvec2(event.x, event.y) - pressAt_);
  switch (drag_) {
    case Drag::None:
      return SeedAction::None;
    case Drag::Trackball:
      return trackball_.handle(to3dPane(event)) ? SeedAction::Redraw : SeedAction::None;
    case Drag::Click:
      if (moved > kClickSlop) drag_ = Drag::None;  // a drag over nothing does nothing
      return SeedAction::None;
    case Drag::RightClick:
      if (moved <= kClickSlop) return SeedAction::None;
      drag_ = Drag::WindowLevel;
      [[fallthrough]];
    case Drag::WindowLevel: {
      const PixelRect pane = layout_.paneRect(dragAxis_);
      const double range = std::max(histogram_.maximum() - histogram_.minimum(), 1e-6);
      const double dx = (event.x - pressAt_.x) / pane.size.x;
      const double dy = (event.y - pressAt_.y) / pane.size.y;
      window_ = std::max(dragWindow_ + dx * range, range * 1e-3);
      level_ = dragLevel_ - dy * range;  // up brightens the darker end's cut-off
      markAllDirty();
      return SeedAction::Redraw;
    }
    case Drag::Seed: {
      glm::ivec3 v = layout_.pickClamped(dragAxis_, event.x, event.y);
      if (dragSeed_ >= seeds_.size() || v == seeds_[dragSeed_]) return SeedAction::None;
      seeds_[dragSeed_] = v;
      moveSlicesThrough(v, dragAxis_);
      markAllDirty();
      message_ = "seed " + std::to_string(dragSeed_ + 1) + " moved to " + voxelText(v);
      return SeedAction::Redraw;
    }
  }
  return SeedAction::None;
}

SeedAction SeedPickingView::release(const InputEvent& event) {
  const Drag drag = std::exchange(drag_, Drag::None);
  const double moved = glm::length(glm::dvec2(event.x, event.y) - pressAt_);
  switch (drag) {
    case Drag::Trackball:
      trackball_.handle(to3dPane(event));
      return SeedAction::Redraw;
    case Drag::Click: {
      if (moved > kClickSlop || event.button != MouseButton::Left) return SeedAction::None;
      const std::optional<SlicePick> pick = layout_.pick(event.x, event.y);
      if (!pick || pick->axis != dragAxis_) return SeedAction::None;
      return placeSeed(*pick);
    }
    case Drag::RightClick: {
      if (moved > kClickSlop) return SeedAction::None;
      const std::optional<std::size_t> seed = seedNear(dragAxis_, event.x, event.y);
      if (!seed) return SeedAction::None;
      message_ = "seed " + std::to_string(*seed + 1) + " " + voxelText(seeds_[*seed]) + " removed";
      seeds_.erase(seeds_.begin() + std::ptrdiff_t(*seed));
      markAllDirty();
      return SeedAction::Redraw;
    }
    case Drag::Seed:
    case Drag::WindowLevel:
      return SeedAction::Redraw;
    case Drag::None:
      return SeedAction::None;
  }
  return SeedAction::None;
}

SeedAction SeedPickingView::placeSeed(const SlicePick& pick) {
  if (seeds_.size() >= kMaxSeeds) {
    message_ =
        "three seeds are placed: drag one to move it, right-click it or press Backspace "
        "to remove one";
    return SeedAction::Redraw;
  }
  seeds_.push_back(pick.voxel);
  moveSlicesThrough(pick.voxel, pick.axis);
  markAllDirty();
  message_ = "seed " + std::to_string(seeds_.size()) + " at " + voxelText(pick.voxel);
  return SeedAction::Redraw;
}

std::optional<std::size_t> SeedPickingView::seedNear(SliceAxis axis, double x, double y) const {
  const int normal = normalIndexAxis(axis);
  std::optional<std::size_t> best;
  double bestDistance = kGrabRadius;
  for (std::size_t n = 0; n < seeds_.size(); ++n) {
    if (seeds_[n][normal] != layout_.slice(axis)) continue;
    const double d = glm::length(layout_.pixelOf(axis, seeds_[n]) - glm::dvec2(x, y));
    if (d <= bestDistance) {
      bestDistance = d;
      best = n;
    }
  }
  return best;
}

void SeedPickingView::moveSlicesThrough(const glm::ivec3& voxel, std::optional<SliceAxis> except) {
  glm::ivec3 slices = layout_.slices();
  for (SliceAxis axis : kSliceAxes) {
    if (except && *except == axis) continue;
    slices[normalIndexAxis(axis)] = voxel[normalIndexAxis(axis)];
  }
  layout_.setSlices(slices);
}

SeedAction SeedPickingView::scrollSlice(SliceAxis axis, int step) {
  glm::ivec3 slices = layout_.slices();
  const int normal = normalIndexAxis(axis);
  slices[normal] += step;
  layout_.setSlices(slices);
  if (layout_.slices() == slices) paintDirty_[std::size_t(axis)] = true;
  return layout_.slices()[normal] == slices[normal] ? SeedAction::Redraw : SeedAction::None;
}

void SeedPickingView::moveThresholds(int which, int direction, bool coarse) {
  const double lo = histogram_.minimum();
  const double hi = histogram_.maximum();
  const double step = std::max(hi - lo, 1e-6) * (coarse ? 0.1 : 0.01) * direction;
  if (which == 0)
    lower_ = std::clamp(lower_ + step, std::min(lo, upper_), std::max(upper_, lo));
  else
    upper_ = std::clamp(upper_ + step, std::min(lower_, hi), std::max(hi, lower_));
  markAllDirty();
}

void SeedPickingView::resetWindowLevel() {
  const double p1 = histogram_.percentile(1.0);
  double p99 = histogram_.percentile(99.0);
  if (!(p99 > p1)) p99 = p1 + 1.0;
  window_ = p99 - p1;
  level_ = 0.5 * (p1 + p99);
  markAllDirty();
}

SeedAction SeedPickingView::key(const InputEvent& event) {
  const bool shift = (event.mods & interact::mod::Shift) != 0;
  switch (event.key) {
    case key::Enter:
    case kKeypadEnter: {
      std::string why;
      if (ready(why)) {
        message_ = "running the pipeline";
        return SeedAction::Run;
      }
      message_ = "not ready: " + why;
      return SeedAction::Redraw;
    }
    case key::Backspace:
    case key::Delete:
      if (seeds_.empty()) return SeedAction::None;
      message_ =
          "seed " + std::to_string(seeds_.size()) + " " + voxelText(seeds_.back()) + " removed";
      seeds_.pop_back();
      markAllDirty();
      return SeedAction::Redraw;
    case key::PageUp:
    case key::PageDown:
      if (auto axis = layout_.paneAt(cursor_.x, cursor_.y))
        return scrollSlice(*axis, event.key == key::PageUp ? 1 : -1);
      return SeedAction::None;
    case key::Left:
    case key::Right:
      moveThresholds(0, event.key == key::Right ? 1 : -1, shift);
      return SeedAction::Redraw;
    case key::Down:
    case key::Up:
      moveThresholds(1, event.key == key::Up ? 1 : -1, shift);
      return SeedAction::Redraw;
    case key::A + ('r' - 'a'):
      resetWindowLevel();
      return SeedAction::Redraw;
    case key::A + ('t' - 'a'):
      tint_ = !tint_;
      markAllDirty();
      return SeedAction::Redraw;
    case key::Space:
      trackballHomed_ = false;  // back to the oblique home view
      resize(layout_.windowSize().x, layout_.windowSize().y);
      return SeedAction::Redraw;
    default:
      return SeedAction::None;
  }
}

std::vector<std::string> SeedPickingView::infoLines() const {
  std::vector<std::string> lines;
  std::string seeds = "Seeds (i,j,k):";
  for (std::size_t n = 0; n < kMaxSeeds; ++n) {
    std::string v = "-";
    if (n < seeds_.size()) {
      const glm::ivec3& s = seeds_[n];
      v = "(" + std::to_string(s.x) + "," + std::to_string(s.y) + "," + std::to_string(s.z) + ")";
    }
    seeds += " " + std::to_string(n + 1) + " " + v;
  }
  lines.push_back(seeds);
  lines.push_back("Thresholds: lower " + number(lower_) + "  upper " + number(upper_) +
                  (tint_ ? "" : "  (tint off)"));
  char inside[96];
  std::snprintf(inside, sizeof(inside), "Inside: %llu voxels, %.1f ml",
                static_cast<unsigned long long>(voxelsInside()), millilitresInside());
  lines.push_back(inside);
  lines.push_back("Window " + number(window_) + "  level " + number(level_) + "  (range " +
                  number(histogram_.minimum()) + ".." + number(histogram_.maximum()) + ")");
  std::string why;
  lines.push_back(ready(why) ? "Ready: Enter runs the pipeline" : "To do: " + why);
  return lines;
}

void SeedPickingView::draw(render::Renderer& renderer, render::TextOverlay& text, int width,
                           int height, double now) {
  if (layout_.windowSize() != glm::ivec2(width, height)) resize(width, height);
  trackball_.update(now);

  SlicePaint paint;
  paint.window = window_;
  paint.level = level_;
  paint.tint = tint_;
  paint.lower = lower_;
  paint.upper = upper_;
  paint.seeds = seeds_;
  for (SliceAxis axis : kSliceAxes) {
    const std::size_t a = std::size_t(axis);
    const int slice = layout_.slice(axis);
    if (placedSlice_[a] != slice) {
      scene_->place(axis, slice);
      placedSlice_[a] = slice;
      paintDirty_[a] = true;
    }
    if (paintDirty_[a]) {
      scene_->paint(*volume_, axis, slice, paint);
      paintDirty_[a] = false;
    }
  }

  render::Renderer::clear({0, 0, width, height}, kSeparator);
  for (SliceAxis axis : kSliceAxes) {
    const glm::ivec4 viewport = layout_.viewport(axis);
    render::Renderer::clear(viewport, kBackground);
    renderer.beginFrame(*scene_->quadNode(axis));
    renderer.drawView(layout_.viewMatrix(axis), layout_.projectionMatrix(axis), viewport);
    renderer.endFrame();
  }
  const glm::ivec4 viewport3d = layout_.viewport3d();
  render::Renderer::clear(viewport3d, kBackground3d);
  render::ViewCamera camera;
  camera.fovyDegrees = trackball_.fovyDegrees;
  camera.viewMatrix = trackball_.viewMatrix();
  camera.fitClipPlanes(scene_->volumeBound());
  renderer.beginFrame(*scene_->root());
  renderer.drawView(camera.viewMatrix,
                    camera.projectionMatrix(double(viewport3d.z) / double(viewport3d.w)),
                    viewport3d);
  renderer.endFrame();

  text.begin({width, height});
  drawOverlay(text);
  text.draw();
}

void SeedPickingView::drawOverlay(render::TextOverlay& text) {
  const glm::ivec3 slices = layout_.slices();
  const float line = text.lineHeight();
  for (SliceAxis axis : kSliceAxes) {
    const SliceOrientation& o = layout_.orientation(axis);
    const PixelRect pane = layout_.paneRect(axis);
    const PixelRect image = layout_.imageRect(axis);
    const int slice = layout_.slice(axis);

    // Where the other two slices cut this one.
    const int across = slices[o.horizontal];
    const int down = slices[o.vertical];
    const glm::dvec2 cross =
        layout_.pixelOfDisplay(axis, glm::dvec2(o.rightward ? across : o.size.x - 1 - across,
                                                o.downward ? down : o.size.y - 1 - down));
    text.addRect({glm::vec2(float(std::floor(cross.x)), float(image.topLeft.y)),
                  glm::vec2(1.0f, float(image.size.y))},
                 kCrosshair);
    text.addRect({glm::vec2(float(image.topLeft.x), float(std::floor(cross.y))),
                  glm::vec2(float(image.size.x), 1.0f)},
                 kCrosshair);

    // Seeds on this slice as discs, those a few slices away as faint rings.
    for (std::size_t n = 0; n < seeds_.size(); ++n) {
      const int distance = seeds_[n][o.normal] - slice;
      if (std::abs(distance) > kNearSlices) continue;
      const glm::dvec2 at = layout_.pixelOf(axis, seeds_[n]);
      glm::vec4 colour = seedColour(n);
      if (distance == 0) {
        addDisc(text, at, kSeedRadius + 1.5, 0.0, glm::vec4(0.0f, 0.0f, 0.0f, 0.8f));
        addDisc(text, at, kSeedRadius, 0.0, colour);
        text.addText(glm::vec2(at + glm::dvec2(kSeedRadius + 2.0, -kSeedRadius - line)),
                     std::to_string(n + 1), colour);
      } else {
        colour.a = 0.55f;
        addDisc(text, at, kSeedRadius, kSeedRadius - 1.5, colour);
      }
    }

    // Name, slice number and the patient directions at the image's edges.
    std::string name = sliceAxisName(axis);
    name[0] = char(name[0] - 'a' + 'A');
    static constexpr char kIndexName[] = {'i', 'j', 'k'};
    const std::string label = name + "  " + kIndexName[o.normal] + " " + std::to_string(slice) +
                              "/" + std::to_string(volume_->geometry.dims[o.normal] - 1);
    render::PanelStyle labelStyle;
    labelStyle.text = kLabel;
    labelStyle.background = glm::vec4(0.0f, 0.0f, 0.0f, 0.5f);
    text.addPanel(glm::vec2(pane.topLeft), {label}, labelStyle);
    // The patient directions just inside the image's edges, as ITK-SNAP shows them.
    const char right = patientLetter(o.screenRight);
    const char up = patientLetter(o.screenUp);
    const glm::vec2 glyph = text.measure("M");
    const glm::vec2 mid(image.topLeft + 0.5 * image.size);
    const glm::vec2 lo(image.topLeft);
    const glm::vec2 hi(image.topLeft + image.size);
    const float inset = 3.0f;
    text.addText({hi.x - inset - glyph.x, mid.y - glyph.y * 0.5f}, std::string(1, right), kLetter);
    text.addText({lo.x + inset, mid.y - glyph.y * 0.5f}, std::string(1, oppositeLetter(right)),
                 kLetter);
    text.addText({mid.x - glyph.x * 0.5f, lo.y + inset}, std::string(1, up), kLetter);
    text.addText({mid.x - glyph.x * 0.5f, hi.y - inset - glyph.y},
                 std::string(1, oppositeLetter(up)), kLetter);
  }

  // The info text and the keys in the 3D pane's corners.
  const PixelRect pane3d = layout_.paneRect3d();
  std::vector<std::string> info = infoLines();
  if (!message_.empty()) info.push_back("> " + message_);
  render::PanelStyle style;
  style.background = glm::vec4(0.0f, 0.0f, 0.0f, 0.55f);
  const float room = float(pane3d.size.x) - 8.0f - 2.0f * text.panelSize({""}, style).x;
  const std::vector<std::string> infoShown = wrapped(text, info, room);
  const ScreenBox infoBox =
      text.addPanel(glm::vec2(pane3d.topLeft) + glm::vec2(4.0f), infoShown, style);
  const std::vector<std::string> keys =
      wrapped(text,
              {"click: seed  drag: move  right-click/Bksp: remove",
               "wheel/PgUp/PgDn: slice  Shift/right drag: W/L",
               "Left/Right: lower  Down/Up: upper  (Shift: x10)",
               "r: reset W/L  t: tint  Enter: run  space: 3D home"},
              room);
  style.text = glm::vec4(0.75f, 0.75f, 0.75f, 1.0f);
  const glm::vec2 keysSize = text.panelSize(keys, style);
  // The keys only where they leave half the 3D pane to the slices (a big font on a small window
  // would hide it).
  if (infoBox.size.y + keysSize.y + 12.0f <= 0.5f * float(pane3d.size.y)) {
    text.addPanel(glm::vec2(float(pane3d.topLeft.x) + 4.0f,
                            float(pane3d.topLeft.y + pane3d.size.y) - keysSize.y - 4.0f),
                  keys, style);
  }

  if (progress_) {
    const glm::vec2 window(layout_.windowSize());
    const float barWidth = std::min(window.x * 0.6f, 640.0f);
    const float barHeight = std::max(line * 1.4f, 12.0f);
    const glm::vec2 topLeft(0.5f * (window.x - barWidth), 0.5f * (window.y - barHeight));
    const glm::vec2 labelSize = text.measure(progress_->label);
    const render::ScreenBox box{topLeft - glm::vec2(10.0f, 14.0f + labelSize.y),
                                glm::vec2(barWidth + 20.0f, barHeight + 24.0f + labelSize.y)};
    text.addRect({box.topLeft - glm::vec2(1.0f), box.size + glm::vec2(2.0f)},
                 glm::vec4(0.5f, 0.5f, 0.55f, 0.9f));
    text.addRect({box.topLeft, box.size}, glm::vec4(0.08f, 0.08f, 0.1f, 0.92f));
    text.addText({0.5f * (window.x - labelSize.x), topLeft.y - labelSize.y - 6.0f},
                 progress_->label);
    text.addRect({topLeft, {barWidth, barHeight}}, glm::vec4(0.25f, 0.25f, 0.3f, 1.0f));
    const float fraction = float(std::clamp(progress_->fraction, 0.0, 1.0));
    text.addRect({topLeft, {barWidth * fraction, barHeight}}, glm::vec4(0.2f, 0.75f, 0.35f, 1.0f));
  }
}

}  // namespace hes::seeds
