// hes-view in a window, on a private Xvfb server, driven by --script (the same path as a
// person's input): what the window shows against an offscreen render, osgviewer's keys,
// screenshots, stereo, and kiosk mode (idle turning and home, the exit chord, a model that
// fails to load). Images are measured, not compared with golden pixels.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "ImageMeasures.h"
#include "XvfbServer.h"
#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "sg/io/Registry.h"
#include "sg/nodes/HapticNode.h"

namespace {

namespace fs = std::filesystem;

const glm::ivec3 kBackground(51, 51, 102);  // osgviewer's clear colour, as hes-view uses

class HesViewWindow : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = hes_test::XvfbServer::start(why_).release(); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void SetUp() override {
    if (!server_) GTEST_SKIP() << "no X server for window tests: " << why_;
  }

  // Runs hes-view with a script (its text) and arguments in the private display.
  hes_test::CommandResult view(const std::string& script, std::vector<std::string> args) {
    const fs::path scriptFile = dir_ / ("script" + std::to_string(runs_++) + ".txt");
    hes_test::writeText(scriptFile, script);
    args.insert(args.end(), {"--script", scriptFile.string(), "--samples", "0"});
    // Mesa's teardown under AddressSanitizer trips LeakSanitizer's tracer; leaks are checked
    // by the offscreen tests.
    return hes_test::run(hesView(), args, {server_->environment(), "ASAN_OPTIONS=detect_leaks=0"});
  }
  sg::ref_ptr<sg::Image> image(const fs::path& file) {
    sg::ImageResult read = registry_.readImage(file);
    EXPECT_TRUE(read.ok()) << read.message();
    return read.ok() ? read.object() : sg::ref_ptr<sg::Image>();
  }
  static std::string hesView() { return (hes_test::binDir() / "hes-view").string(); }
  static std::string organ() { return (hes_test::sourceDir() / "data/sample/organ.ply").string(); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }

  static hes_test::XvfbServer* server_;
  static std::string why_;
  hes_test::TempDir dir_;
  sg::Registry registry_;
  int runs_ = 0;
};

hes_test::XvfbServer* HesViewWindow::server_ = nullptr;
std::string HesViewWindow::why_;

// The fraction of pixels inside a box (x, y, w, h; y down) that differ between two images.
double differentIn(const sg::Image& a, const sg::Image& b, glm::ivec4 box) {
  int different = 0;
  for (int y = box.y; y < box.y + box.w; ++y)
    for (int x = box.x; x < box.x + box.z; ++x) {
      const std::size_t i = (std::size_t(y) * a.width + x) * 3;
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(a.data[i + c]) - int(b.data[i + c])) > 8) {
          ++different;
          break;
        }
    }
  return double(different) / (box.z * box.w);
}

TEST_F(HesViewWindow, ShowsWhatTheOffscreenRenderShows) {
  const auto offscreen =
      hes_test::run(hesView(), {organ(), "--offscreen", "640x480", "--output", at("offscreen.png")},
                    {"ASAN_OPTIONS=detect_leaks=0"});
  ASSERT_EQ(offscreen.exitCode, 0) << offscreen.err;
  const auto r =
      view("0.3 screenshot " + at("window.png") + "\n0.4 quit\n", {organ(), "--window", "640x480"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("screenshot: " + at("window.png")), std::string::npos) << r.out;
  auto window = image(at("window.png")), reference = image(at("offscreen.png"));
  ASSERT_TRUE(window && reference);
  EXPECT_EQ(window->width, 640);
  EXPECT_EQ(window->height, 480);
  const auto w = hes_test::ImageMeasures::of(*window, kBackground);
  const auto o = hes_test::ImageMeasures::of(*reference, kBackground);
  EXPECT_GT(w.coverage, 0.05);
  EXPECT_NEAR(w.coverage, o.coverage, 0.01);
  EXPECT_NEAR(w.centroid.x, o.centroid.x, 2.0);
  EXPECT_NEAR(w.centroid.y, o.centroid.y, 2.0);
  EXPECT_LT(hes_test::differentFraction(*window, *reference), 0.01);
}

TEST_F(HesViewWindow, WireframeRotateAndHomeKeys) {
  const auto r =
      view("0.3 screenshot " + at("home.png") + "\n0.4 key w\n0.6 screenshot " + at("wire.png") +
               "\n0.7 key w\n0.8 press left 320 240\n0.9 move 380 240\n1.0 move 440 250"
               "\n1.0 release left 440 250\n1.2 screenshot " +
               at("turned.png") + "\n1.3 key space\n1.5 screenshot " + at("home-again.png") +
               "\n1.6 quit\n",
           {organ(), "--window", "640x480"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto home = image(at("home.png")), wire = image(at("wire.png")), turned = image(at("turned.png")),
       again = image(at("home-again.png"));
  ASSERT_TRUE(home && wire && turned && again);
  const auto h = hes_test::ImageMeasures::of(*home, kBackground);
  const auto w = hes_test::ImageMeasures::of(*wire, kBackground);
  EXPECT_LT(w.coverage, h.coverage * 0.9) << "wireframe leaves the background between edges";
  EXPECT_GT(w.coverage, 0.01);
  EXPECT_GT(hes_test::differentFraction(*home, *turned), 0.02) << "a left drag turns the model";
  EXPECT_LT(hes_test::differentFraction(*home, *again), 0.002) << "space goes back home";
}

TEST_F(HesViewWindow, StatisticsHelpAndScreenshotKey) {
  const std::string prefix = at("shot-");
  const auto r =
      view("0.3 screenshot " + at("plain.png") +
               "\n0.4 key s\n0.5 key s\n0.5 char ?\n0.8 screenshot " + at("panels.png") +
               "\n0.9 key c\n1.0 key c\n1.2 key escape\n5.0 screenshot " + at("late.png") + "\n",
           {organ(), "--window", "640x480", "--screenshot-prefix", prefix});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto plain = image(at("plain.png")), panels = image(at("panels.png"));
  ASSERT_TRUE(plain && panels);
  // The statistics panel sits at the top left, the help at the top right, both over background.
  EXPECT_GT(differentIn(*plain, *panels, {10, 10, 150, 80}), 0.3);
  EXPECT_GT(differentIn(*plain, *panels, {500, 10, 130, 80}), 0.3);
  EXPECT_LT(differentIn(*plain, *panels, {0, 400, 640, 80}), 0.01)
      << "below the panels nothing changes";
  EXPECT_TRUE(fs::exists(prefix + "0.png")) << r.out;
  EXPECT_TRUE(fs::exists(prefix + "1.png")) << r.out;
  EXPECT_FALSE(fs::exists(at("late.png"))) << "Esc quits";
}

TEST_F(HesViewWindow, PresetKeysSayTheStiffnessOnScreen) {
  const auto r = view("0.3 screenshot " + at("before.png") + "\n0.4 key 4\n0.7 screenshot " +
                          at("f4.png") + "\n0.8 quit\n",
                      {organ(), "--window", "640x480"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto before = image(at("before.png")), f4 = image(at("f4.png"));
  ASSERT_TRUE(before && f4);
  // "Liver F4: cirrhosis (13.0 kPa)" at the bottom centre; the model above it unchanged.
  EXPECT_GT(differentIn(*before, *f4, {120, 400, 400, 70}), 0.1);
  EXPECT_LT(differentIn(*before, *f4, {0, 0, 640, 300}), 0.001);
}

TEST_F(HesViewWindow, SideBySideStereoAndQuadBufferFallback) {
  const auto r = view("0.3 screenshot " + at("sbs.png") + "\n0.4 quit\n",
                      {organ(), "--window", "640x480", "--stereo", "side-by-side"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto sbs = image(at("sbs.png"));
  ASSERT_TRUE(sbs);
  const auto m = hes_test::ImageMeasures::of(*sbs, kBackground);
  EXPECT_GT(m.coverage, 0.03);
  EXPECT_NEAR(m.centroid.x, 320.0, 40.0) << "one eye in each half";

  // Xvfb offers no quad-buffer visual: the chosen fallback, said on stderr, or a failure.
  const auto q = view("0.3 screenshot " + at("quad.png") + "\n0.4 quit\n",
                      {organ(), "--window", "640x480", "--stereo", "quad-buffer",
                       "--quad-buffer-fallback", "anaglyph"});
  ASSERT_EQ(q.exitCode, 0) << q.err;
  EXPECT_NE(q.err.find("quad-buffer"), std::string::npos) << q.err;
  EXPECT_NE(q.err.find("anaglyph"), std::string::npos) << q.err;
  auto quad = image(at("quad.png"));
  ASSERT_TRUE(quad);
  const auto a = hes_test::ImageMeasures::of(*quad, kBackground);
  EXPECT_GT(a.coverage, 0.03);
  const auto none = view("0.4 quit\n", {organ(), "--window", "640x480", "--stereo", "quad-buffer",
                                        "--quad-buffer-fallback", "none"});
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_NE(none.err.find("quad-buffer"), std::string::npos) << none.err;
}

TEST_F(HesViewWindow, KioskTurnsWhenIdleIgnoresEscapeAndLeavesByTheChord) {
  const fs::path config = dir_ / "kiosk.json";
  hes_test::writeText(config, R"({"idle_rotate_after_s": 0.3, "rotate_degrees_per_s": 60,
                                  "home_after_s": null, "model": ")" +
                                  organ() + "\"}");
  const auto r = view("0.2 screenshot " + at("k0.png") + "\n1.5 screenshot " + at("k1.png") +
                          "\n1.6 key escape\n1.6 key q\n1.8 screenshot " + at("k2.png") +
                          "\n2.0 keydown ctrl\n2.0 keydown alt\n2.0 keydown shift\n2.1 key q"
                          "\n4.0 screenshot " +
                          at("k3.png") + "\n",
                      {"--kiosk", config.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto k0 = image(at("k0.png")), k1 = image(at("k1.png"));
  ASSERT_TRUE(k0 && k1);
  EXPECT_EQ(k0->width, 1280) << "fullscreen on the only monitor";
  EXPECT_EQ(k0->height, 720);
  EXPECT_GT(hes_test::differentFraction(*k0, *k1), 0.01) << "it turned while nobody touched it";
  EXPECT_TRUE(fs::exists(at("k2.png"))) << "Escape and q do not leave a kiosk";
  EXPECT_FALSE(fs::exists(at("k3.png"))) << "the exit chord does";
}

TEST_F(HesViewWindow, KioskKeepsTheLastModelWhenAFileFailsToLoad) {
  const fs::path model = dir_ / "model.ply";
  fs::copy_file(organ(), model);
  const fs::path config = dir_ / "kiosk.json";
  hes_test::writeText(config, R"({"idle_rotate_after_s": null, "model": "model.ply"})");
  // The model is replaced by garbage while the kiosk runs (the kiosk checks once a second).
  std::thread breaker([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1200));
    hes_test::writeText(model, "ply\nformat garbage\n");
  });
  const auto r = view("0.5 screenshot " + at("good.png") + "\n3.5 screenshot " + at("bad.png") +
                          "\n3.6 keydown ctrl\n3.6 keydown alt\n3.6 keydown shift\n3.6 key q\n",
                      {"--kiosk", config.string()});
  breaker.join();
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("model.ply"), std::string::npos) << r.err;
  auto good = image(at("good.png")), bad = image(at("bad.png"));
  ASSERT_TRUE(good && bad);
  const auto g = hes_test::ImageMeasures::of(*good, kBackground);
  const auto b = hes_test::ImageMeasures::of(*bad, kBackground);
  EXPECT_NEAR(b.coverage, g.coverage, 0.03) << "the last good model stays";
  // The message panel sits at the bottom centre.
  EXPECT_GT(differentIn(*good, *bad, {440, 620, 400, 90}), 0.05);

  // A kiosk whose model never loads runs too, and says so.
  hes_test::writeText(config, R"({"model": "missing.osgt"})");
  const auto m = view("0.5 screenshot " + at("none.png") +
                          "\n0.6 keydown ctrl\n0.6 keydown alt\n0.6 keydown shift\n0.6 key q\n",
                      {"--kiosk", config.string()});
  ASSERT_EQ(m.exitCode, 0) << m.err;
  EXPECT_NE(m.err.find("missing.osgt"), std::string::npos) << m.err;
  auto none = image(at("none.png"));
  ASSERT_TRUE(none);
  EXPECT_GT(hes_test::ImageMeasures::of(*none, kBackground).coverage, 0.005) << "a message";
}

// The sim device in the window: the mouse puts the tip over the model, the wheel pushes it in;
// the loop runs, touches, pushes back, and a stiffer preset pushes back harder. (28 steps of
// 0.5 mm: 4 mm past the surface from the 10 mm hover, below the device's 3 N.)
TEST_F(HesViewWindow, TheSimulatedTipTouchesTheModelAndPushesBack) {
  // A HapticNode is what the loop touches: the organ as the pipeline's scene has it.
  const fs::path scene = dir_ / "organ.osgt";
  {
    sg::NodeResult read = registry_.readNode(organ());
    ASSERT_TRUE(read.ok()) << read.message();
    auto haptic = sg::HapticNode::create();
    haptic->addChild(read.object());
    auto written = registry_.writeNode(*haptic, scene);
    ASSERT_TRUE(written.ok()) << written.message();
  }
  auto poke = [&](const char* preset, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {scene.string(), "--window", "640x480", "--haptic", "sim"};
    args.insert(args.end(), extra.begin(), extra.end());
    return view(std::string("0.3 move 320 240\n0.4 key ") + preset +
                    "\n0.5 scroll 0 14\n0.7 scroll 0 14\n1.5 screenshot " + at("poke.png") +
                    "\n1.6 quit\n",
                args);
  };
  auto number = [](const std::string& out, const std::string& key) {
    const auto at = out.find(key + ": ");
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + key.size() + 2));
  };
  const auto soft = poke("1");
  ASSERT_EQ(soft.exitCode, 0) << soft.err;
  EXPECT_NE(soft.out.find("haptics: sim"), std::string::npos) << soft.out;
  EXPECT_GT(number(soft.out, "haptic_ticks"), 500.0) << soft.out;
  EXPECT_GT(number(soft.out, "haptic_contact_ticks"), 50.0) << soft.out;
  const double softForce = number(soft.out, "haptic_max_force_n");
  EXPECT_GT(softForce, 0.01) << soft.out;
  const auto hard = poke("5");
  ASSERT_EQ(hard.exitCode, 0) << hard.err;
  EXPECT_GT(number(hard.out, "haptic_max_force_n"), 2.0 * softForce) << hard.out;
  // The patient's own value: 25 kPa given directly (the e key is no preset), or as the MR
  // elastography shear modulus it comes from (E = 3 G).
  const auto own = poke("e", {"--stiffness-kpa", "25"});
  ASSERT_EQ(own.exitCode, 0) << own.err;
  EXPECT_GT(number(own.out, "haptic_max_force_n"), 2.0 * softForce) << own.out;
  const auto both =
      hes_test::run(hesView(), {scene.string(), "--stiffness-kpa", "25", "--shear-kpa", "8"});
  EXPECT_NE(both.exitCode, 0) << "--stiffness-kpa and --shear-kpa exclude each other";

  const auto none = view("0.3 quit\n", {scene.string(), "--haptic", "nosuch"});
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_NE(none.err.find("nosuch"), std::string::npos) << none.err;
  const auto list = hes_test::run(hesView(), {"--list-devices"});
  EXPECT_EQ(list.exitCode, 0) << list.err;
  EXPECT_NE(list.out.find("sim"), std::string::npos) << list.out;
}

TEST_F(HesViewWindow, BadScriptsAndNoDisplay) {
  const fs::path script = dir_ / "bad.txt";
  hes_test::writeText(script, "0.1 key w\n0.2 jump 3\n");
  const auto r =
      hes_test::run(hesView(), {organ(), "--script", script.string()}, {server_->environment()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find(script.string() + ":2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("jump"), std::string::npos) << r.err;

  const auto n = hes_test::run(hesView(), {organ()}, {"DISPLAY=", "WAYLAND_DISPLAY="});
  EXPECT_EQ(n.exitCode, 1);
  EXPECT_NE(n.err.find("--offscreen"), std::string::npos) << n.err;

  const auto missing = hes_test::run(hesView(), {at("nothing.osgt")}, {server_->environment()});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("nothing.osgt"), std::string::npos) << missing.err;
}

}  // namespace
