#include "liver/LiverPreset.h"

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

namespace hes::pipeline {

namespace fs = std::filesystem;

namespace {

const std::set<std::string>& knownSteps() {
  static const std::set<std::string> steps{"levelset",     "surface", "smooth",  "decimate_hpm",
                                           "decimate_lpm", "uv",      "texture", "scene"};
  return steps;
}

std::string valueText(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  std::ostringstream text;
  text << value.get<double>();
  return text.str();
}

}  // namespace

std::variant<LiverPreset, sg::Diagnostic> loadLiverPreset(const std::string& nameOrFile,
                                                          const fs::path& program) {
  std::error_code ec;
  fs::path file = nameOrFile;
  if (!fs::is_regular_file(file, ec)) {
    std::vector<fs::path> folders;
    if (const char* env = std::getenv("HES_PRESET_PATH")) folders.emplace_back(env);
    const fs::path self = program.empty() ? fs::read_symlink("/proc/self/exe", ec) : program;
    if (!self.empty()) folders.push_back(self.parent_path() / ".." / "share/hes/presets");
    folders.emplace_back(HES_SOURCE_PRESETS);
    file.clear();
    for (const auto& folder : folders) {
      const fs::path candidate = folder / (nameOrFile + ".json");
      if (fs::is_regular_file(candidate, ec)) {
        file = candidate;
        break;
      }
    }
    if (file.empty()) {
      std::string searched;
      for (const auto& folder : folders)
        searched += "\n  " + folder.string();
      return sg::Diagnostic::inFile(
          nameOrFile, "no such preset file, nor a preset of that name in:" + searched);
    }
  }
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(buffer.str());
  } catch (const nlohmann::json::parse_error& e) {
    return sg::Diagnostic::atByte(file.string(), e.byte, "not JSON: " + std::string(e.what()));
  }
  if (!json.is_object()) return sg::Diagnostic::inFile(file.string(), "a preset is a JSON object");
  LiverPreset preset;
  preset.file = file;
  preset.name = file.stem().string();
  for (const auto& [step, values] : json.items()) {
    if (step == "description") continue;
    if (!knownSteps().count(step)) {
      return sg::Diagnostic::inFile(file.string(), "unknown step '" + step +
                                                       "' (levelset, surface, smooth, "
                                                       "decimate_hpm, decimate_lpm, uv, texture, "
                                                       "scene)");
    }
    if (!values.is_object()) {
      return sg::Diagnostic::inFile(file.string(), "step '" + step + "' must be an object");
    }
    for (const auto& [key, value] : values.items()) {
      if (!value.is_primitive() || value.is_null()) {
        return sg::Diagnostic::inFile(
            file.string(), "'" + step + "." + key + "' must be a number, text or true/false");
      }
      preset.steps[step][key] = valueText(value);
    }
  }
  return preset;
}

}  // namespace hes::pipeline
