#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <variant>

#include "pipeline/stage/Stage.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

// Parameters for the steps of the liver pipeline, by step: "surface", "smooth", "decimate_hpm",
// "decimate_lpm", "uv", "texture", "scene" (and "levelset" for what the command line leaves).
struct LiverPreset {
  std::string name;
  std::filesystem::path file;
  std::map<std::string, ParameterValues> steps;
};

// `nameOrFile` is a JSON file, or the name of one in the preset folders: HES_PRESET_PATH (a
// folder), then share/hes/presets beside the installed program, then the source tree's.
std::variant<LiverPreset, sg::Diagnostic> loadLiverPreset(const std::string& nameOrFile,
                                                          const std::filesystem::path& program);

}  // namespace hes::pipeline
