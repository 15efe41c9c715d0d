#pragma once

// A case of ../shared/data (case.json, its DICOM series and expert mask) read with HES's own
// readers: the DICOM stage's readDicomSeries and libpipeline's MetaImage reader.

#include <filesystem>
#include <optional>
#include <string>

#include "ThresholdLevelSet.h"

namespace hes_test_levelset {

struct SharedCase {
  hes::pipeline::LevelSetParameters parameters;  // seeds, lower, upper from case.json
  sg::ref_ptr<hes::pipeline::ImageVolume> image;
  sg::ref_ptr<hes::pipeline::LabelVolume> truth;
};

std::optional<SharedCase> loadSharedCase(const std::filesystem::path& caseDir, std::string& error);

double dice(const hes::pipeline::LabelVolume& a, const hes::pipeline::LabelVolume& b);

}  // namespace hes_test_levelset
