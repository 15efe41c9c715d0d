#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "DicomSliceHeader.h"
#include "sg/io/Diagnostic.h"

namespace hes::pipeline::dicom {

struct DicomSeriesFiles {
  std::string uid;
  std::vector<DicomSliceHeader> slices;  // in path order
};

// Every file under a folder, recursively, sorted by path and sorted into series.
struct DicomFolderScan {
  std::vector<DicomSeriesFiles> series;  // in the order their first file was met
  std::size_t notDicom = 0;
  std::string firstNotDicom;  // relative to the folder
  std::size_t notImage = 0;
  std::string firstNotImage;
  struct Broken {
    std::string name;
    std::string reason;
  };
  std::vector<Broken> broken;
  std::optional<sg::Diagnostic> error;  // the folder itself is missing or unreadable
};

DicomFolderScan scanDicomFolder(const std::filesystem::path& folder);

// `file` as a user reads it in a message: relative to `folder` where it lies inside it.
std::string relativeName(const std::filesystem::path& folder, const std::filesystem::path& file);

}  // namespace hes::pipeline::dicom
