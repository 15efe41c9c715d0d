#include "SharedCase.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <variant>

#include "DicomSeriesReader.h"
#include "pipeline/io/MetaImage.h"

namespace fs = std::filesystem;
using namespace hes::pipeline;

namespace hes_test_levelset {

namespace {

sg::ref_ptr<ImageVolume> readSeries(const fs::path& folder, std::string& error) {
  DicomReadResult r = readDicomSeries(folder, {});
  if (!r.ok()) error = r.error ? r.error->format() : folder.string() + ": no volume";
  return r.ok() ? r.volume : nullptr;
}

sg::ref_ptr<LabelVolume> readTruth(const fs::path& path, std::string& error) {
  if (fs::is_directory(path)) {  // a DICOM mask series, 0/255
    auto t = readSeries(path, error);
    if (!t) return nullptr;
    auto mask = LabelVolume::create(t->geometry);
    for (std::size_t q = 0; q < t->voxels.size(); ++q)
      mask->voxels[q] = t->voxels[q] > 0;
    return mask;
  }
  auto read = readLabelVolume(path);
  if (auto* d = std::get_if<sg::Diagnostic>(&read)) {
    error = d->format();
    return nullptr;
  }
  return std::get<sg::ref_ptr<LabelVolume>>(read);
}

}  // namespace

std::optional<SharedCase> loadSharedCase(const fs::path& caseDir, std::string& error) {
  std::ifstream in(caseDir / "case.json");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!in || j.is_discarded()) {
    error = (caseDir / "case.json").string() + ": cannot read";
    return std::nullopt;
  }
  SharedCase c;
  c.parameters.lower = j.at("lower").get<double>();
  c.parameters.upper = j.at("upper").get<double>();
  for (const auto& s : j.at("seeds_ijk"))
    c.parameters.seeds.push_back({s[0].get<int>(), s[1].get<int>(), s[2].get<int>()});
  c.image = readSeries(caseDir / j.at("series").get<std::string>(), error);
  if (!c.image) return std::nullopt;
  // "ground_truth" is a path followed by a description: "liver_mask_dicom/ (DICOM series, ...)".
  std::string truth = j.at("ground_truth").get<std::string>();
  truth = truth.substr(0, truth.find(' '));
  if (!truth.empty() && truth.back() == '/') truth.pop_back();
  c.truth = readTruth(caseDir / truth, error);
  if (!c.truth) return std::nullopt;
  if (!c.truth->geometry.sameGrid(c.image->geometry, 1e-2)) {
    error = "truth and image grids differ";
    return std::nullopt;
  }
  return c;
}

double dice(const LabelVolume& a, const LabelVolume& b) {
  std::size_t both = 0, na = 0, nb = 0;
  for (std::size_t q = 0; q < a.voxels.size() && q < b.voxels.size(); ++q) {
    const bool x = a.voxels[q] != 0, y = b.voxels[q] != 0;
    both += x && y;
    na += x;
    nb += y;
  }
  return na + nb ? 2.0 * double(both) / double(na + nb) : 1.0;
}

}  // namespace hes_test_levelset
