#include "interact/KioskConfig.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

#include "sg/io/FileIO.h"
#include "sg/nodes/TissuePresets.h"

namespace hes::interact {
namespace {

using nlohmann::json;

constexpr std::uintmax_t kConfigSizeLimit = 1 << 20;

// A mistake in a value, with the key path it was found under; turned into a Diagnostic at the
// end so that every message names the file and, where the key can be found, its line.
struct ConfigError {
  std::vector<std::string> path;
  std::string message;
  bool namesItsKey = false;  // the message already says which key; no "path: " prefix
};

std::string joinPath(const std::vector<std::string>& path) {
  std::string text;
  for (const auto& part : path) {
    if (!text.empty() && part.front() != '[') text += '.';
    text += part;
  }
  return text;
}

// Where `"key"` followed by a colon first appears at or after `from`; nlohmann keeps no
// positions, so the key is searched for in the text (an escaped spelling is simply not found).
std::optional<std::size_t> findKey(std::string_view text, const std::string& key,
                                   std::size_t from) {
  const std::string quoted = json(key).dump(-1, ' ', false, json::error_handler_t::replace);
  for (std::size_t at = text.find(quoted, from); at != std::string_view::npos;
       at = text.find(quoted, at + 1)) {
    std::size_t after = at + quoted.size();
    while (after < text.size() && std::isspace(static_cast<unsigned char>(text[after])))
      ++after;
    if (after < text.size() && text[after] == ':') return at;
  }
  return std::nullopt;
}

std::optional<std::size_t> locate(std::string_view text, const std::vector<std::string>& path) {
  std::optional<std::size_t> at;
  for (const auto& part : path) {
    if (part.front() == '[') break;  // array elements: the array's key is as close as we get
    const auto found = findKey(text, part, at ? *at + 1 : 0);
    if (!found) return at;
    at = found;
  }
  return at;
}

sg::Diagnostic diagnosticAt(std::string_view text, std::size_t offset, const std::string& file,
                            std::string message) {
  offset = std::min(offset, text.size());
  const std::string_view before = text.substr(0, offset);
  const auto line = std::uint32_t(1 + std::count(before.begin(), before.end(), '\n'));
  const std::size_t lineStart = before.rfind('\n');
  const auto column =
      std::uint32_t(lineStart == std::string_view::npos ? offset + 1 : offset - lineStart);
  return sg::Diagnostic::at(file, line, column, std::move(message));
}

std::string typeName(const json& value) {
  return std::string(value.type_name());
}

double finiteNumber(const json& value, const std::vector<std::string>& path,
                    const std::string& expected) {
  if (!value.is_number())
    throw ConfigError{path, "expected " + expected + ", got " + typeName(value)};
  const double number = value.get<double>();
  if (!std::isfinite(number))
    throw ConfigError{path, "expected " + expected + ", got " + value.dump()};
  return number;
}

double seconds(const json& value, const std::vector<std::string>& path) {
  const double s = finiteNumber(value, path, "a number of seconds");
  if (s < 0.0) throw ConfigError{path, "a time cannot be negative (got " + value.dump() + ")"};
  return s;
}

std::optional<double> secondsOrNever(const json& value, const std::vector<std::string>& path) {
  if (value.is_null()) return std::nullopt;
  if (!value.is_number())
    throw ConfigError{path, "expected a number of seconds or null (never), got " + typeName(value)};
  return seconds(value, path);
}

NamedKey keyName(const json& value, const std::vector<std::string>& path) {
  if (!value.is_string()) throw ConfigError{path, "expected a key name, got " + typeName(value)};
  NamedKey key = keyFromName(value.get<std::string>());
  if (key.codes.empty())
    throw ConfigError{path, "unknown key name " + value.dump() +
                                " (letters, digits, f1-f12, escape, space, enter, tab, "
                                "backspace, arrows, ctrl, alt, shift, super)"};
  return key;
}

std::vector<NamedKey> exitChord(const json& value, const std::vector<std::string>& path) {
  if (!value.is_array())
    throw ConfigError{path, "expected a list of key names, got " + typeName(value)};
  if (value.empty()) throw ConfigError{path, "an empty chord: the kiosk could not be left"};
  std::vector<NamedKey> chord;
  for (std::size_t i = 0; i < value.size(); ++i) {
    auto elementPath = path;
    elementPath.push_back("[" + std::to_string(i) + "]");
    NamedKey key = keyName(value[i], elementPath);
    for (const auto& earlier : chord) {
      if (earlier.codes == key.codes)
        throw ConfigError{elementPath, "'" + key.name + "' is in the chord twice"};
    }
    chord.push_back(std::move(key));
  }
  if (std::all_of(chord.begin(), chord.end(), [](const NamedKey& k) { return k.isModifier(); }))
    throw ConfigError{path, "the exit chord needs a key besides ctrl, alt, shift and super"};
  return chord;
}

std::string presetList() {
  std::string names;
  for (const auto& preset : sg::tissuePresets())
    names += preset.name + ", ";
  return names + "healthy, cirrhosis";
}

std::vector<HealthKey> healthKeys(const json& value, const std::vector<std::string>& path) {
  if (!value.is_object())
    throw ConfigError{path,
                      "expected an object of key name -> health state, got " + typeName(value)};
  std::vector<HealthKey> keys;
  for (const auto& [name, state] : value.items()) {
    auto keyPath = path;
    keyPath.push_back(name);
    HealthKey health;
    health.key = keyName(json(name), keyPath);
    if (health.key.isModifier()) throw ConfigError{keyPath, "a modifier cannot be a health key"};
    if (state.is_string()) {
      const auto preset = sg::findTissuePreset(state.get<std::string>());
      if (!preset)
        throw ConfigError{keyPath, state.dump() + " is not a health state (one of " + presetList() +
                                       ", or a stiffness in kPa)"};
      health.preset = preset->name;
      health.youngsModulusKPa = preset->youngsModulusKPa;
    } else if (state.is_number()) {
      health.youngsModulusKPa = finiteNumber(state, keyPath, "a stiffness in kPa");
      if (health.youngsModulusKPa <= 0.0)
        throw ConfigError{keyPath, "a stiffness must be positive (got " + state.dump() + " kPa)"};
    } else {
      throw ConfigError{keyPath, "expected a health state (" + presetList() +
                                     ") or a stiffness in kPa, got " + typeName(state)};
    }
    for (const auto& earlier : keys) {
      if (earlier.key.codes == health.key.codes)
        throw ConfigError{keyPath, "'" + name + "' is the same key as '" + earlier.key.name + "'"};
    }
    keys.push_back(std::move(health));
  }
  return keys;
}

// nlohmann keeps the last of two equal keys without a word; a config with both is a mistake.
struct DuplicateKeyCheck {
  std::vector<std::set<std::string>> objects;
  std::optional<std::string> duplicate;

  bool operator()(int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) objects.emplace_back();
    if (event == json::parse_event_t::object_end && !objects.empty()) objects.pop_back();
    if (event == json::parse_event_t::key && !objects.empty() && parsed.is_string() &&
        !objects.back().insert(parsed.get<std::string>()).second && !duplicate)
      duplicate = parsed.get<std::string>();
    return true;
  }
};

// nlohmann's text without its "[json.exception.parse_error.101] parse error at line 1,
// column 2: " prefix: the position is given the project's way instead.
std::string jsonErrorMessage(const std::string& what) {
  std::size_t start = 0;
  if (const std::size_t bracket = what.find("] "); bracket != std::string::npos)
    start = bracket + 2;
  if (const std::size_t column = what.find("column ", start); column != std::string::npos) {
    if (const std::size_t colon = what.find(": ", column); colon != std::string::npos)
      start = colon + 2;
  }
  return what.substr(start);
}

void applyKey(KioskConfig& config, const std::string& name, const json& value,
              const std::filesystem::path& folder) {
  const std::vector<std::string> path{name};
  if (name == "monitor") {
    if (!value.is_number_integer() || value.get<std::int64_t>() < 0 ||
        value.get<std::int64_t>() > 1024)
      throw ConfigError{path, "expected a monitor index (0 is the primary), got " + value.dump()};
    config.monitor = value.get<int>();
  } else if (name == "idle_rotate_after_s") {
    config.idleRotateAfterS = secondsOrNever(value, path);
  } else if (name == "rotate_degrees_per_s") {
    config.rotateDegreesPerS = finiteNumber(value, path, "a number of degrees per second");
  } else if (name == "home_after_s") {
    config.homeAfterS = secondsOrNever(value, path);
  } else if (name == "home_animation_s") {
    config.homeAnimationS = seconds(value, path);
  } else if (name == "exit_chord") {
    config.exitChord = exitChord(value, path);
  } else if (name == "health_keys") {
    config.healthKeys = healthKeys(value, path);
  } else if (name == "model") {
    if (!value.is_string()) throw ConfigError{path, "expected a file name, got " + typeName(value)};
    const std::filesystem::path model = value.get<std::string>();
    config.model = model.empty() || model.is_absolute() || folder.empty() ? model : folder / model;
  } else if (name == "message_seconds") {
    config.messageSeconds = seconds(value, path);
  } else {
    throw ConfigError{path,
                      "unknown key \"" + name +
                          "\" (known: monitor, idle_rotate_after_s, rotate_degrees_per_s, "
                          "home_after_s, home_animation_s, exit_chord, health_keys, model, "
                          "message_seconds)",
                      true};
  }
}

void checkConflicts(const KioskConfig& config) {
  for (const auto& health : config.healthKeys) {
    for (const auto& chordKey : config.exitChord) {
      if (health.key.codes == chordKey.codes)
        throw ConfigError{{"health_keys", health.key.name},
                          "'" + health.key.name + "' is also a key of the exit chord"};
    }
  }
}

}  // namespace

std::vector<NamedKey> KioskConfig::defaultExitChord() {
  return {keyFromName("ctrl"), keyFromName("alt"), keyFromName("shift"), keyFromName("q")};
}

std::vector<HealthKey> KioskConfig::defaultHealthKeys() {
  // Keys 1 to 5 for the presets in their order (F0, F2, F3, F4, F4+), as in the viewer.
  std::vector<HealthKey> keys;
  int digit = 1;
  for (const sg::TissuePreset& preset : sg::tissuePresets())
    keys.push_back({keyFromName(std::to_string(digit++)), preset.name, preset.youngsModulusKPa});
  return keys;
}

KioskConfigResult parseKioskConfig(std::string_view text, const std::string& fileName) {
  KioskConfigResult result;
  json document;
  DuplicateKeyCheck duplicates;
  try {
    document = json::parse(text.begin(), text.end(), std::ref(duplicates), true, false);
  } catch (const json::parse_error& e) {
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    result.error =
        diagnosticAt(text, offset, fileName, "invalid JSON: " + jsonErrorMessage(e.what()));
    return result;
  } catch (const json::exception& e) {
    result.error = sg::Diagnostic::inFile(fileName, "invalid JSON: " + jsonErrorMessage(e.what()));
    return result;
  }
  try {
    if (duplicates.duplicate)
      throw ConfigError{
          {*duplicates.duplicate}, "duplicate key \"" + *duplicates.duplicate + "\"", true};
    if (!document.is_object())
      throw ConfigError{{}, "expected a JSON object of settings, got " + typeName(document)};
    const std::filesystem::path folder = std::filesystem::path(fileName).parent_path();
    for (const auto& [name, value] : document.items())
      applyKey(result.config, name, value, folder);
    checkConflicts(result.config);
  } catch (const ConfigError& e) {
    const std::string message =
        e.path.empty() || e.namesItsKey ? e.message : joinPath(e.path) + ": " + e.message;
    const auto at = e.path.empty() ? std::optional<std::size_t>(0) : locate(text, e.path);
    result.error =
        at ? diagnosticAt(text, *at, fileName, message) : sg::Diagnostic::inFile(fileName, message);
    result.config = KioskConfig{};
  } catch (const json::exception& e) {
    result.error = sg::Diagnostic::inFile(fileName, jsonErrorMessage(e.what()));
    result.config = KioskConfig{};
  }
  return result;
}

KioskConfigResult loadKioskConfig(const std::optional<std::filesystem::path>& file) {
  if (!file) return {};
  auto bytes = sg::readFileBytes(*file, kConfigSizeLimit);
  if (auto* error = std::get_if<sg::Diagnostic>(&bytes)) {
    KioskConfigResult result;
    result.error = std::move(*error);
    return result;
  }
  return parseKioskConfig(std::get<std::string>(bytes), file->string());
}

}  // namespace hes::interact
