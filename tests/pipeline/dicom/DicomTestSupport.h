#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "DicomSeriesReader.h"

namespace dicom_test {

namespace fs = std::filesystem;

fs::path caseDir(const std::string& name);

struct CaseInfo {
  glm::ivec3 dims{0};
  glm::dvec3 spacing{0.0};
  std::vector<glm::ivec3> seeds;
  long liverVoxels = 0;
};
CaseInfo readCase(const std::string& name);

// Copies the files of `from` (not its subfolders) into `to`, made if missing.
void copyFiles(const fs::path& from, const fs::path& to);

// Every message a read or a listing produced (without the paths they name).
std::vector<std::string> messages(const hes::pipeline::DicomReadResult& r);
std::vector<std::string> messages(const hes::pipeline::DicomSeriesList& r);

// Fails the test if a message holds a PatientName part, PatientID or birth date of the shared
// real series (read here with DCMTK).
void expectNoPatientData(const std::vector<std::string>& messages);

// The stored pixel values of one file, read with DCMTK itself, as doubles with the rescale
// applied: an independent reference for the reader.
std::vector<double> referencePixels(const fs::path& file);

bool contains(const std::string& text, const std::string& part);

}  // namespace dicom_test
