// hes-view: shows any scene file the registry reads, as osgviewer: in a window with a trackball
// and osgviewer's keys, in stereo, as a clinic's kiosk, or offscreen for tests and benchmarks.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "OffscreenCommand.h"
#include "OffscreenSlices.h"
#include "WindowCommand.h"
#include "interact/KioskConfig.h"
#include "sg/haptics/DeviceList.h"
#include "sg/nodes/TissuePresets.h"

namespace {

// "i,j,k" with integers.
std::optional<glm::ivec3> parseSeed(const std::string& text) {
  glm::ivec3 seed;
  char comma1 = 0, comma2 = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d %c %d %c %d %c", &seed.x, &comma1, &seed.y, &comma2, &seed.z,
                  &rest) != 5 ||
      comma1 != ',' || comma2 != ',')
    return std::nullopt;
  return seed;
}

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

  hes::ClinicRequest clinic;
  clinic.program = argv[0];
  std::vector<std::string> seedTexts;
  bool runOffscreenFlow = false;
  auto* dicomOption =
      app.add_option("--dicom", clinic.dicom,
                     "the clinic flow: show the series' three slices to place three seeds and "
                     "set the threshold window, then Enter runs the pipeline (README: The "
                     "clinic flow)")
          ->type_name("DIR");
  auto* volumeOption = app.add_option("--volume", clinic.volume, "the clinic flow on a MetaImage")
                           ->type_name("FILE")
                           ->excludes(dicomOption);
  auto* caseOption =
      app.add_option("--case", clinic.caseDir,
                     "the clinic flow on a case folder, starting from its case.json's seeds and "
                     "window (also the case.json a run writes)")
          ->type_name("DIR")
          ->excludes(dicomOption)
          ->excludes(volumeOption);
  app.add_option("--series", clinic.series, "SeriesInstanceUID when the folder holds several");
  app.add_option("--seed", seedTexts, "a seed voxel i,j,k to start from (up to three times)")
      ->type_name("I,J,K");
  app.add_option("--lower", clinic.lower, "the threshold window's lower end to start from");
  app.add_option("--upper", clinic.upper, "the threshold window's upper end to start from");
  app.add_option("--out", clinic.out,
                 "where a run from the seed view writes the model (default out/liver)")
      ->type_name("DIR");
  app.add_option("--preset", clinic.preset,
                 "the pipeline's parameters: a preset name or JSON file (default: the case's, else "
                 "paper)");
  app.add_flag("--run", runOffscreenFlow,
               "with --offscreen: run the pipeline on the given seeds and window, as Enter does");

  std::string haptic;
  bool listDevices = false;
  app.add_option("--haptic", haptic,
                 "a haptic device: sim (the mouse is the tip, the wheel pushes it in), "
                 "hid[:VID:PID[:SERIAL]], or none (the clinic flow's default is sim)")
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
  std::string shading = "auto";
  app.add_option("--shading", shading,
                 "forward, deferred (a visibility buffer: each covered pixel shaded once) or auto "
                 "(deferred on a software rasteriser such as llvmpipe; the default)")
      ->check(CLI::IsMember({"auto", "forward", "deferred"}))
      ->type_name("MODE");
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
  request.shading = shading == "forward"    ? hes::render::Shading::Forward
                    : shading == "deferred" ? hes::render::Shading::Deferred
                                            : hes::render::Shading::Automatic;
  request.files = files;

  const bool flow = dicomOption->count() + volumeOption->count() + caseOption->count() > 0;
  if (flow) {
    if (!files.empty() || kiosk) {
      std::cerr << "hes-view: --dicom, --volume and --case show a series to place seeds on; "
                   "give no model files and no --kiosk with them\n";
      return 2;
    }
    if (seedTexts.size() > 3) {
      std::cerr << "hes-view: at most three --seed\n";
      return 2;
    }
    for (const std::string& text : seedTexts) {
      auto seed = parseSeed(text);
      if (!seed) {
        std::cerr << "hes-view: --seed takes a voxel as i,j,k, not '" << text << "'\n";
        return 2;
      }
      clinic.seeds.push_back(*seed);
    }
  } else if (!seedTexts.empty() || clinic.lower || clinic.upper || runOffscreenFlow) {
    std::cerr << "hes-view: --seed, --lower, --upper and --run go with --dicom, --volume or "
                 "--case\n";
    return 2;
  }
  if (runOffscreenFlow && size.empty()) {
    std::cerr << "hes-view: --run goes with --offscreen (in a window, Enter runs)\n";
    return 2;
  }

  if (!size.empty() && flow) {
    if (!scriptFile.empty() || !haptic.empty() || request.stereo.stereo()) {
      std::cerr << "hes-view: the seed view offscreen takes no --script, --haptic or --stereo\n";
      return 2;
    }
    hes::OffscreenSlicesRequest slices;
    slices.clinic = clinic;
    slices.output = request.output;
    slices.run = runOffscreenFlow;
    if (!parseSize("--offscreen", size, slices.size)) return 2;
    return hes::runOffscreenSlices(sg::Registry::instance(), slices, std::cout, std::cerr);
  }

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
  window.shading = request.shading;
  window.stereo = request.stereo;
  window.screenshotPrefix = screenshotPrefix;
  // The clinic flow ends with a model to poke: the simulated device unless one is named.
  window.haptic = haptic == "none" ? std::string() : (flow && haptic.empty() ? "sim" : haptic);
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
  } else if (flow) {
    window.clinic = clinic;
  } else if (files.empty()) {
    std::cerr << "hes-view: no file to show (hes-view FILE...; --help lists the options)\n";
    return 2;
  }
  return hes::runWindow(sg::Registry::instance(), std::move(window), request.quadBufferRequired,
                        std::cout, std::cerr);
}
