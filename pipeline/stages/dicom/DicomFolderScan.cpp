#include "DicomFolderScan.h"

#include <algorithm>
#include <system_error>

namespace hes::pipeline::dicom {

namespace fs = std::filesystem;

std::string relativeName(const fs::path& folder, const fs::path& file) {
  const fs::path relative = file.lexically_relative(folder);
  if (relative.empty() || *relative.begin() == "..") return file.string();
  return relative.string();
}

DicomFolderScan scanDicomFolder(const fs::path& folder) {
  DicomFolderScan scan;
  const std::string where = folder.string();
  std::error_code ec;
  const fs::file_status status = fs::status(folder, ec);
  if (ec || !fs::exists(status)) {
    scan.error = sg::Diagnostic::inFile(where, "no such folder");
    return scan;
  }
  if (!fs::is_directory(status)) {
    scan.error = sg::Diagnostic::inFile(where, "not a folder (give the folder of the series)");
    return scan;
  }
  std::vector<fs::path> files;
  fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    scan.error = sg::Diagnostic::inFile(where, "cannot list the folder: " + ec.message());
    return scan;
  }
  for (const fs::recursive_directory_iterator end; it != end; it.increment(ec)) {
    if (ec) break;
    std::error_code fileEc;
    if (it->is_regular_file(fileEc)) files.push_back(it->path());
  }
  if (ec) {
    scan.error = sg::Diagnostic::inFile(where, "cannot list the folder: " + ec.message());
    return scan;
  }
  std::sort(files.begin(), files.end());

  for (const fs::path& file : files) {
    DicomFileScan one = scanDicomFile(file);
    switch (one.kind) {
      case DicomFileKind::notDicom:
        if (scan.notDicom++ == 0) scan.firstNotDicom = relativeName(folder, file);
        break;
      case DicomFileKind::notImage:
        if (scan.notImage++ == 0) scan.firstNotImage = relativeName(folder, file);
        break;
      case DicomFileKind::broken:
        scan.broken.push_back({relativeName(folder, file), one.reason});
        break;
      case DicomFileKind::slice: {
        auto series = std::find_if(scan.series.begin(), scan.series.end(),
                                   [&](const auto& s) { return s.uid == one.header.seriesUid; });
        if (series == scan.series.end()) {
          scan.series.push_back({one.header.seriesUid, {}});
          series = scan.series.end() - 1;
        }
        series->slices.push_back(std::move(one.header));
        break;
      }
    }
  }
  return scan;
}

}  // namespace hes::pipeline::dicom
