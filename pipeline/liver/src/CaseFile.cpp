#include "liver/CaseFile.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>

#include "pipeline/stage/Runner.h"

namespace hes::pipeline {

std::variant<CaseFile, sg::Diagnostic> readCaseFile(const std::filesystem::path& caseDir) {
  using Json = nlohmann::json;
  const std::filesystem::path file = caseDir / "case.json";
  const std::string where = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    return sg::Diagnostic::inFile(where, "no case.json in the case folder");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) return sg::Diagnostic::inFile(where, "cannot open");
  Json root;
  try {
    root = Json::parse(in);
  } catch (const Json::parse_error& e) {
    return sg::Diagnostic::atByte(where, static_cast<std::int64_t>(e.byte), e.what());
  }
  if (!root.is_object()) return sg::Diagnostic::inFile(where, "a case file is a JSON object");
  CaseFile result;
  if (!root.contains("series") || !root["series"].is_string() ||
      root["series"].get<std::string>().empty()) {
    return sg::Diagnostic::inFile(where, "\"series\": the DICOM folder, relative to the case");
  }
  result.series = caseDir / root["series"].get<std::string>();
  const auto number = [&](const char* key, double& out) -> bool {
    if (!root.contains(key) || !root[key].is_number()) return false;
    out = root[key].get<double>();
    return std::isfinite(out);
  };
  if (!number("lower", result.lower) || !number("upper", result.upper)) {
    return sg::Diagnostic::inFile(where, "\"lower\" and \"upper\" must be numbers");
  }
  const Json* seeds = root.contains("seeds_ijk") ? &root["seeds_ijk"] : nullptr;
  if (!seeds || !seeds->is_array() || seeds->size() != 3) {
    return sg::Diagnostic::inFile(where, "\"seeds_ijk\" must hold three [i, j, k]");
  }
  for (const auto& seed : *seeds) {
    if (!seed.is_array() || seed.size() != 3 || !seed[0].is_number_integer() ||
        !seed[1].is_number_integer() || !seed[2].is_number_integer()) {
      return sg::Diagnostic::inFile(where, "\"seeds_ijk\": each seed is [i, j, k] in whole voxels");
    }
    const auto in32 = [](long long v) { return v >= -(1ll << 30) && v <= (1ll << 30); };
    const long long i = seed[0].get<long long>(), j = seed[1].get<long long>(),
                    k = seed[2].get<long long>();
    if (!in32(i) || !in32(j) || !in32(k)) {
      return sg::Diagnostic::inFile(where, "\"seeds_ijk\": a seed index is out of range");
    }
    result.seeds.emplace_back(int(i), int(j), int(k));
  }
  if (root.contains("ground_truth")) {
    if (!root["ground_truth"].is_string()) {
      return sg::Diagnostic::inFile(where, "\"ground_truth\" must be a path");
    }
    const std::string text = root["ground_truth"].get<std::string>();
    const std::string first = text.substr(0, text.find_first_of(" \t"));
    if (!first.empty()) result.groundTruth = caseDir / first;
  }
  if (root.contains("preset")) {
    if (!root["preset"].is_string()) {
      return sg::Diagnostic::inFile(where, "\"preset\" must be a preset name or file");
    }
    result.preset = root["preset"].get<std::string>();
  }
  return result;
}

std::optional<sg::Diagnostic> writeCaseFile(const CaseFile& file,
                                            const std::filesystem::path& caseDir) {
  using Json = nlohmann::json;
  Json root;
  root["series"] = file.series.generic_string();
  Json seeds = Json::array();
  for (const auto& s : file.seeds)
    seeds.push_back({s.x, s.y, s.z});
  root["seeds_ijk"] = seeds;
  root["seeds_note"] =
      "voxel indices [column i, row j, slice k], k counted along the slice normal from the "
      "first slice in patient order";
  root["lower"] = file.lower;
  root["upper"] = file.upper;
  if (file.dims.x > 0) {
    root["dims"] = {file.dims.x, file.dims.y, file.dims.z};
    root["spacing_mm"] = {file.spacingMm.x, file.spacingMm.y, file.spacingMm.z};
  }
  if (!file.groundTruth.empty()) root["ground_truth"] = file.groundTruth.generic_string();
  if (!file.preset.empty()) root["preset"] = file.preset;
  return hes::pipeline::writeTextFile(caseDir / "case.json", root.dump(2) + "\n");
}

}  // namespace hes::pipeline
