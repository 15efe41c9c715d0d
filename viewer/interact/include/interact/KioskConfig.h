#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interact/Keys.h"
#include "sg/io/Diagnostic.h"

namespace hes::interact {

// A key that sets the model's health state: a fibrosis preset of sg/nodes/TissuePresets.h or a
// Young's modulus given in kPa.
struct HealthKey {
  NamedKey key;
  std::string preset;  // the preset's name ("F0", "F4", ...); empty when given as a number
  double youngsModulusKPa = 0.0;
};

// Kiosk mode's settings (`hes-view --kiosk [config.json]`). The defaults are what a kiosk gets
// with no file. Times are seconds; nullopt means "never".
struct KioskConfig {
  int monitor = 0;  // index into the monitors the window system lists; 0 is the primary
  std::optional<double> idleRotateAfterS = 20.0;
  double rotateDegreesPerS = 6.0;  // negative turns the other way
  std::optional<double> homeAfterS = 60.0;
  double homeAnimationS = 2.0;
  std::vector<NamedKey> exitChord = defaultExitChord();
  std::vector<HealthKey> healthKeys = defaultHealthKeys();
  std::filesystem::path model;  // empty: the files on the command line; relative to the config
  double messageSeconds = 5.0;

  static std::vector<NamedKey> defaultExitChord();    // ctrl+alt+shift+q
  static std::vector<HealthKey> defaultHealthKeys();  // 1..5 -> F0, F2, F3, F4, F4+
};

struct KioskConfigResult {
  KioskConfig config;
  std::optional<sg::Diagnostic> error;  // set when the file was not usable
  bool ok() const { return !error.has_value(); }
};

// Parses the JSON text of a config; `fileName` names it in messages (file:line:column: ...),
// and a relative "model" is taken relative to its folder.
KioskConfigResult parseKioskConfig(std::string_view text, const std::string& fileName);
// Reads and parses a config file; with no file, the defaults.
KioskConfigResult loadKioskConfig(const std::optional<std::filesystem::path>& file);

}  // namespace hes::interact
