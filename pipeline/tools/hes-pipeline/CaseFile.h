#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <variant>
#include <vector>

#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

// What `segment --case DIR` takes from DIR/case.json, the file every shared case and the phantom
// carry (../shared/data/README.md): paths resolved against DIR.
struct CaseFile {
  std::filesystem::path series;  // the DICOM series folder
  std::vector<glm::ivec3> seeds;
  double lower = 0.0, upper = 0.0;
  // The reference mask: a .mha/.mhd or a DICOM folder; empty when the case names none. The key
  // holds a path followed by a note ("liver_mask.mha (MetaImage, ...)"): the first word counts.
  std::filesystem::path groundTruth;
};

std::variant<CaseFile, sg::Diagnostic> readCaseFile(const std::filesystem::path& caseDir);

}  // namespace hes::pipeline
