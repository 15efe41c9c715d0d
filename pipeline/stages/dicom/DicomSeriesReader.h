#pragma once

#include <cstddef>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/volume/Volume.h"
#include "sg/core/ref_ptr.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline {

struct DicomReadOptions {
  // The SeriesInstanceUID to read; empty reads the folder's only series.
  std::string seriesUid;
};

struct DicomReadResult {
  sg::ref_ptr<ImageVolume> volume;  // null on error
  std::string seriesUid;
  std::string modality;
  std::vector<sg::Diagnostic> warnings;
  std::optional<sg::Diagnostic> error;

  bool ok() const { return !error && volume; }
};

// One series of a folder, described without anything that identifies the patient.
struct DicomSeriesInfo {
  std::string uid;
  std::string description;  // SeriesDescription
  std::string modality;
  std::size_t fileCount = 0;
  glm::ivec3 dims{0};  // Columns, Rows, number of files
};

struct DicomSeriesList {
  std::vector<DicomSeriesInfo> series;
  std::vector<sg::Diagnostic> warnings;
  std::optional<sg::Diagnostic> error;  // the folder is missing or unreadable
};

// Reads one series of the DICOM files under `folder` (recursively) into a volume in patient
// coordinates (LPS mm): voxel (i, j, k) is column i, row j of the k-th slice in order along the
// slice normal; direction columns are the row cosine, the column cosine and their cross
// product; origin is the first slice's ImagePositionPatient; spacing z comes from the positions;
// values are RescaleSlope * stored + RescaleIntercept. Files that are not DICOM are skipped with
// a warning; a broken series (gaps, duplicates, mixed sizes, truncated or undecodable slices) is
// an error naming the files. No message carries patient-identifying tags. Never throws.
DicomReadResult readDicomSeries(const std::filesystem::path& folder,
                                const DicomReadOptions& options = {});

// The series under `folder`, in the order their first file (by path) was met.
DicomSeriesList listDicomSeries(const std::filesystem::path& folder);

}  // namespace hes::pipeline
