#include "DicomSeriesReader.h"

#include <exception>
#include <new>

#include "DicomFolderScan.h"
#include "DicomPixelDecoder.h"
#include "DicomSliceStack.h"

namespace hes::pipeline {

namespace {

namespace fs = std::filesystem;
using namespace dicom;

// 2^30 voxels (4 GiB of floats): far beyond any CT or MR series (512 x 512 x 2000 is half a
// billion), and a bound on what a few tiny compressed files with hostile headers can allocate.
constexpr std::size_t kMaxVoxels = std::size_t(1) << 30;

std::string describe(const DicomSeriesFiles& s) {
  const DicomSliceHeader& h = s.slices.front();
  std::string line = (s.uid.empty() ? std::string("(no SeriesInstanceUID)") : s.uid) + ": " +
                     std::to_string(s.slices.size()) + " slice(s) of " + std::to_string(h.columns) +
                     " x " + std::to_string(h.rows);
  if (!h.modality.empty()) line += ", " + h.modality;
  if (!h.seriesDescription.empty()) line += ", \"" + h.seriesDescription + "\"";
  return line;
}

std::string seriesList(const DicomFolderScan& scan) {
  std::string list;
  for (const auto& s : scan.series)
    list += "\n  " + describe(s);
  return list;
}

std::vector<sg::Diagnostic> skippedFiles(const std::string& where, const DicomFolderScan& scan) {
  std::vector<sg::Diagnostic> out;
  if (scan.notDicom > 0) {
    out.push_back(sg::Diagnostic::inFile(
        where, "skipped " + std::to_string(scan.notDicom) +
                   " file(s) that are not DICOM (the first: " + scan.firstNotDicom + ")"));
  }
  if (scan.notImage > 0) {
    out.push_back(sg::Diagnostic::inFile(
        where, "skipped " + std::to_string(scan.notImage) +
                   " DICOM file(s) without pixel data (the first: " + scan.firstNotImage + ")"));
  }
  return out;
}

DicomReadResult readSeries(const fs::path& folder, const DicomReadOptions& options) {
  DicomReadResult result;
  const std::string where = folder.string();
  auto fail = [&result](sg::Diagnostic d) {
    result.error = std::move(d);
    result.volume = nullptr;
    return result;
  };
  DicomFolderScan scan = scanDicomFolder(folder);
  if (scan.error) return fail(*scan.error);
  result.warnings = skippedFiles(where, scan);
  if (!scan.broken.empty()) {
    std::string message = scan.broken.front().reason;
    if (scan.broken.size() > 1) {
      message += " (and " + std::to_string(scan.broken.size() - 1) + " more broken file(s))";
    }
    return fail(sg::Diagnostic::inFile((folder / scan.broken.front().name).string(), message));
  }
  if (scan.series.empty()) {
    std::string message = scan.notImage > 0
                              ? "no DICOM images (only " + std::to_string(scan.notImage) +
                                    " DICOM file(s) without pixel data)"
                              : std::string("no DICOM files");
    if (scan.notDicom > 0) {
      message += "; " + std::to_string(scan.notDicom) + " file(s) that are not DICOM skipped";
    }
    return fail(sg::Diagnostic::inFile(where, message));
  }

  const DicomSeriesFiles* chosen = nullptr;
  if (!options.seriesUid.empty()) {
    for (const auto& s : scan.series) {
      if (s.uid == options.seriesUid) chosen = &s;
    }
    if (chosen == nullptr) {
      return fail(sg::Diagnostic::inFile(where, "no series with SeriesInstanceUID " +
                                                    options.seriesUid +
                                                    "; the folder holds:" + seriesList(scan)));
    }
  } else if (scan.series.size() > 1) {
    return fail(sg::Diagnostic::inFile(
        where, std::to_string(scan.series.size()) +
                   " series in this folder; choose one by its SeriesInstanceUID (hes-pipeline "
                   "--series UID, or the dicom stage's series parameter):" +
                   seriesList(scan)));
  } else {
    chosen = &scan.series.front();
  }
  result.seriesUid = chosen->uid;
  const std::vector<DicomSliceHeader>& slices = chosen->slices;
  const DicomSliceHeader& first = slices.front();
  result.modality = first.modality;

  std::vector<SlicePlacement> placements;
  placements.reserve(slices.size());
  for (const DicomSliceHeader& h : slices) {
    if (auto why = checkSliceReadable(h))
      return fail(sg::Diagnostic::inFile(h.path.string(), *why));
    if (h.rows != first.rows || h.columns != first.columns) {
      return fail(sg::Diagnostic::inFile(
          where, "mixed image sizes in the series: " + relativeName(folder, first.path) + " is " +
                     std::to_string(first.columns) + " x " + std::to_string(first.rows) + ", " +
                     relativeName(folder, h.path) + " is " + std::to_string(h.columns) + " x " +
                     std::to_string(h.rows) + " (columns x rows)"));
    }
    placements.push_back({relativeName(folder, h.path), h.position, h.orientation, h.pixelSpacing,
                          h.sliceThickness});
  }

  auto stacked = stackSlices(where, placements);
  if (auto* error = std::get_if<sg::Diagnostic>(&stacked)) return fail(*error);
  SliceStack& stack = std::get<SliceStack>(stacked);
  result.warnings.insert(result.warnings.end(), stack.warnings.begin(), stack.warnings.end());
  stack.geometry.dims.x = first.columns;
  stack.geometry.dims.y = first.rows;
  if (stack.geometry.voxelCount() > kMaxVoxels) {
    return fail(sg::Diagnostic::inFile(
        where,
        "the series is too large: " + std::to_string(stack.geometry.voxelCount()) + " voxels"));
  }

  auto volume = ImageVolume::create(stack.geometry);
  volume->modality = first.modality;
  const std::size_t plane = std::size_t(first.columns) * std::size_t(first.rows);
  std::vector<unsigned char> scratch;
  for (std::size_t k = 0; k < stack.order.size(); ++k) {
    const DicomSliceHeader& h = slices[stack.order[k]];
    if (auto why = readSlicePixels(h, volume->voxels.data() + k * plane, scratch)) {
      return fail(sg::Diagnostic::inFile(h.path.string(), *why));
    }
  }
  result.volume = volume;
  return result;
}

}  // namespace

DicomReadResult readDicomSeries(const fs::path& folder, const DicomReadOptions& options) {
  try {
    return readSeries(folder, options);
  } catch (const std::bad_alloc&) {
    DicomReadResult result;
    result.error = sg::Diagnostic::inFile(folder.string(), "out of memory reading the series");
    return result;
  } catch (const std::exception& e) {
    DicomReadResult result;
    result.error = sg::Diagnostic::inFile(folder.string(), std::string("cannot read: ") + e.what());
    return result;
  }
}

DicomSeriesList listDicomSeries(const fs::path& folder) {
  DicomSeriesList list;
  try {
    DicomFolderScan scan = scanDicomFolder(folder);
    if (scan.error) {
      list.error = scan.error;
      return list;
    }
    list.warnings = skippedFiles(folder.string(), scan);
    for (const auto& broken : scan.broken) {
      list.warnings.push_back(
          sg::Diagnostic::inFile((folder / broken.name).string(), broken.reason));
    }
    for (const auto& s : scan.series) {
      const DicomSliceHeader& h = s.slices.front();
      list.series.push_back({s.uid, h.seriesDescription, h.modality, s.slices.size(),
                             glm::ivec3(h.columns, h.rows, int(s.slices.size()))});
    }
  } catch (const std::exception& e) {
    list.series.clear();
    list.error = sg::Diagnostic::inFile(folder.string(), std::string("cannot list: ") + e.what());
  }
  return list;
}

}  // namespace hes::pipeline
