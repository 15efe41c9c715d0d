#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

// What `segment --case DIR` takes from DIR/case.json, the file every shared case and the phantom
// carry (../shared/data/README.md), and every liver run writes beside its result: paths resolved
// against DIR.
struct CaseFile {
  std::filesystem::path series;  // the DICOM series folder, or a MetaImage volume file
  std::vector<glm::ivec3> seeds;
  double lower = 0.0, upper = 0.0;
  // The reference mask: a .mha/.mhd or a DICOM folder; empty when the case names none. The key
  // holds a path followed by a note ("liver_mask.mha (MetaImage, ...)"): the first word counts.
  std::filesystem::path groundTruth;
  // The liver preset of the run that wrote the file (a name or a JSON file); empty in the shared
  // cases.
  std::string preset;
  // Written only, for a person's look: the grid of the series (dims zero when unknown).
  glm::ivec3 dims{0};
  glm::dvec3 spacingMm{0.0};
};

std::variant<CaseFile, sg::Diagnostic> readCaseFile(const std::filesystem::path& caseDir);

// DIR/case.json, through a temporary sibling, for `liver --case DIR` to repeat a run. Paths are
// written as given (absolute ones resolve from anywhere). Nothing that names the patient is in a
// CaseFile, so nothing of the kind is written.
std::optional<sg::Diagnostic> writeCaseFile(const CaseFile& file,
                                            const std::filesystem::path& caseDir);

}  // namespace hes::pipeline
