#include "sg/nodes/TissuePresets.h"

#include <algorithm>
#include <cctype>

namespace sg {

const std::vector<TissuePreset>& tissuePresets() {
  static const std::vector<TissuePreset> presets{
      {"F0", "healthy liver", 5.0},        {"F2", "significant fibrosis", 7.5},
      {"F3", "advanced fibrosis", 10.0},   {"F4", "cirrhosis", 13.0},
      {"F4+", "advanced cirrhosis", 25.0},
  };
  return presets;
}

std::optional<TissuePreset> findTissuePreset(std::string_view name) {
  std::string key(name);
  std::transform(key.begin(), key.end(), key.begin(),
                 [](unsigned char c) { return char(std::toupper(c)); });
  if (key == "HEALTHY") key = "F0";
  if (key == "CIRRHOSIS") key = "F4";
  if (key == "ADVANCED-CIRRHOSIS" || key == "ADVANCED") key = "F4+";
  for (const auto& preset : tissuePresets()) {
    if (preset.name == key) return preset;
  }
  return std::nullopt;
}

TissueMaterial tissueMaterial(double youngsModulusKPa) {
  TissueMaterial material;
  material.youngsModulusKPa = youngsModulusKPa;
  return material;
}

}  // namespace sg
