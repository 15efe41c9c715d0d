// hes-view: shows any scene file the registry reads, as osgviewer: in a window with a trackball
// and osgviewer's keys, in stereo, as a clinic's kiosk, or offscreen for tests and benchmarks.

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>

#include "OffscreenCommand.h"
#include "WindowCommand.h"
#include "interact/KioskConfig.h"
#include "sg/haptics/DeviceList.h"
#include "sg/nodes/TissuePresets.h"

namespace {

bool parseSize(const std::string& option, const std::string& text, hes::ImageSize& out) {
  auto parsed = hes::ImageSize::parse(text);
  if (!parsed) {
    std::cerr << "hes-view: " << option << " takes WIDTHxHEIGHT (each 1 to 16384), not '" << text
              << "'\n";
    return false;
  }
  out = *parsed;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"View scene files that HES plugins read (osgviewer's keys; ? shows them).",
               "hes-view"};
  std::vector<std::string> files;
  app.add_option("files", files, "files to show together");

  hes::OffscreenRequest request;
  std::string size;
  app.add_option("--offscreen", size, "render without a window into a WxH framebuffer")
      ->type_name("WxH");
  app.add_option("--frames", request.frames, "frames to render and time (offscreen)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--output", request.output,
                 "image file for the last frame; its extension picks the format");

  std::string windowSize = "1280x720";
  int fullscreen = -1;
  std::string kioskConfig, scriptFile, screenshotPrefix = "hes-view-screenshot-";
  bool kiosk = false, noVsync = false;
  int samples = 4;
  app.add_option("--window", windowSize, "the window's size (default 1280x720)")->type_name("WxH");
  app.add_option("--fullscreen", fullscreen, "start fullscreen on monitor N (0 the primary one)")
      ->expected(0, 1)
      ->default_str("0")
      ->type_name("[N]");
  auto* kioskOption =
      app.add_option("--kiosk", kioskConfig,
                     "kiosk mode, with the settings of a JSON file (README: Kiosk mode)")
          ->expected(0, 1)
          ->type_name("[CONFIG]");
  app.add_option("--script", scriptFile,
                 "replay input and screenshots from a file (README: Scripted input)")
      ->type_name("FILE");
  app.add_option("--screenshot-prefix", screenshotPrefix,
                 "where the c key writes screenshots: PREFIX0.png, PREFIX1.png, ...");
  app.add_option("--samples", samples, "multisampling of the window (default 4, 0 for none)")
      ->check(CLI::Range(0, 16));
  app.add_flag("--no-vsync", noVsync, "draw as fast as possible, not at the display's rate");

  std::string haptic;
  bool listDevices = false;
  app.add_option("--haptic", haptic,
                 "a haptic device: sim (the mouse is the tip, the wheel pushes it in), or "
                 "hid[:VID:PID[:SERIAL]]")
      ->type_name("URI");
  app.add_flag("--list-devices", listDevices, "list the haptic devices present and exit");
  std::optional<double> stiffness, shear;
  auto* stiffnessOption =
      app.add_option("--stiffness-kpa", stiffness,
                     "the patient's liver stiffness (Young's modulus, kPa, as FibroScan gives it) "
                     "for every haptic node")
          ->check(CLI::Range(0.1, 500.0));
  app.add_option("--shear-kpa", shear,
                 "the patient's shear modulus from MR elastography (kPa); E = 3 G")
      ->check(CLI::Range(0.03, 170.0))
      ->excludes(stiffnessOption);

  bool noSpecular = false, noNormalMap = false;
  app.add_flag("--no-specular", noSpecular,
               "drop the shader's specular term (hes_SpecularEnabled 0), for comparison");
  app.add_flag("--no-normal-map", noNormalMap,
               "shade with the mesh's normals, not the normal map (hes_NormalMapEnabled 0)");
  std::string stereoMode = "mono", fallback = "anaglyph";
  app.add_option("--stereo", stereoMode, "stereo mode: " + hes::render::stereoModeNames())
      ->type_name("MODE");
  app.add_option("--eye-separation", request.stereo.eyeSeparation,
                 "distance between the viewer's eyes in metres (default 0.05; negative swaps)")
      ->check(CLI::Range(-1.0, 1.0));
  app.add_option("--screen-distance", request.stereo.screenDistance,
                 "distance from the viewer to the screen in metres (default 0.5)")
      ->check(CLI::Range(0.01, 100.0));
  app.add_flag("--swap-eyes", request.stereo.swapEyes, "give each eye the other's image");
  app.add_flag("--split-eye-aspect", request.stereo.splitOwnAspect,
               "side-by-side, over-under: each half its own aspect, not the frame's squeezed");
  app.add_option("--quad-buffer-fallback", fallback,
                 "what quad-buffer draws without a stereo visual: a mode, or none to fail")
      ->type_name("MODE");
  CLI11_PARSE(app, argc, argv);
  kiosk = kioskOption->count() > 0;
  if (listDevices)
    return sg::haptics::listDevices(sg::Registry::instance(), std::cout, std::cerr, "hes-view");

  if (!std::isfinite(request.stereo.eyeSeparation) ||
      !std::isfinite(request.stereo.screenDistance)) {
    std::cerr << "hes-view: --eye-separation and --screen-distance take finite numbers\n";
    return 2;
  }
  if (auto mode = hes::render::parseStereoMode(stereoMode)) {
    request.stereo.mode = *mode;
  } else {
    std::cerr << "hes-view: --stereo takes one of " << hes::render::stereoModeNames() << ", not '"
              << stereoMode << "'\n";
    return 2;
  }
  auto fallbackMode = hes::render::parseStereoMode(fallback);
  if (fallback == "none") {
    request.quadBufferRequired = true;
  } else if (!fallbackMode || *fallbackMode == hes::render::StereoMode::QuadBuffer) {
    std::cerr << "hes-view: --quad-buffer-fallback takes none or a mode other than quad-buffer, "
                 "not '"
              << fallback << "'\n";
    return 2;
  } else {
    request.stereo.quadBufferFallback = *fallbackMode;
  }
  request.specular = !noSpecular;
  request.normalMap = !noNormalMap;
  request.files = files;

  if (!size.empty()) {
    if (kiosk || !scriptFile.empty()) {
      std::cerr << "hes-view: --offscreen renders frames without input; --kiosk and --script "
                   "need a window\n";
      return 2;
    }
    if (files.empty()) {
      std::cerr << "hes-view: --offscreen needs the files to render\n";
      return 2;
    }
    if (!haptic.empty()) {
      std::cerr << "hes-view: --haptic needs a window (the tip follows the hand live)\n";
      return 2;
    }
    if (!parseSize("--offscreen", size, request.size)) return 2;
    return hes::runOffscreen(sg::Registry::instance(), request, std::cout, std::cerr);
  }

  hes::WindowRequest window;
  window.files = files;
  window.specular = request.specular;
  window.normalMap = request.normalMap;
  window.stereo = request.stereo;
  window.screenshotPrefix = screenshotPrefix;
  window.haptic = haptic;
  if (stiffness) window.stiffnessKPa = *stiffness;
  if (shear) window.stiffnessKPa = sg::youngsModulusFromShearKPa(*shear);
  hes::ImageSize windowPixels;
  if (!parseSize("--window", windowSize, windowPixels)) return 2;
  window.window.width = windowPixels.width;
  window.window.height = windowPixels.height;
  window.window.fullscreenMonitor = fullscreen;
  window.window.samples = samples;
  window.window.vsync = !noVsync;
  if (!scriptFile.empty()) {
    auto script = hes::interact::InputScript::load(scriptFile);
    if (auto* why = std::get_if<sg::Diagnostic>(&script)) {
      std::cerr << "hes-view: " << why->format() << "\n";
      return 2;
    }
    window.script = std::move(std::get<hes::interact::InputScript>(script));
  }
  if (kiosk) {
    auto config = hes::interact::loadKioskConfig(
        kioskConfig.empty() ? std::nullopt : std::optional<std::filesystem::path>(kioskConfig));
    if (!config.ok()) {
      std::cerr << "hes-view: " << config.error->format() << "\n";
      return 2;
    }
    window.kiosk = config.config;
    if (files.empty() && window.kiosk->model.empty()) {
      std::cerr << "hes-view: --kiosk needs a file to show: on the command line or as \"model\" "
                   "in its config\n";
      return 2;
    }
  } else if (files.empty()) {
    std::cerr << "hes-view: no file to show (hes-view FILE...; --help lists the options)\n";
    return 2;
  }
  return hes::runWindow(sg::Registry::instance(), std::move(window), request.quadBufferRequired,
                        std::cout, std::cerr);
}
