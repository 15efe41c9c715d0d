#include "liver/SegmentationSource.h"

#include <charconv>
#include <filesystem>
#include <system_error>

#include "liver/CaseFile.h"
#include "pipeline/stage/Parameters.h"

namespace hes::pipeline {
namespace {

namespace fs = std::filesystem;

// Fills what --case supplies and the command line left out.
std::optional<std::string> applyCase(SegmentationRequest& a, std::string& preset) {
  auto read = readCaseFile(a.caseDir);
  if (auto* error = std::get_if<sg::Diagnostic>(&read)) return error->format();
  const auto& c = std::get<CaseFile>(read);
  // A run from a MetaImage writes its file as the series: read it back as a volume.
  std::error_code ec;
  if (fs::is_regular_file(c.series, ec)) {
    a.volume = c.series.string();
  } else {
    a.dicom = c.series.string();
  }
  if (a.seeds.empty() && a.seedsMm.empty()) {
    for (const auto& s : c.seeds)
      a.seeds.push_back(formatIVec3List({s}));
  }
  if (!a.haveLower) a.lower = c.lower;
  if (!a.haveUpper) a.upper = c.upper;
  a.haveLower = a.haveUpper = true;
  if (a.truth.empty() && !c.groundTruth.empty()) a.truth = c.groundTruth.string();
  preset = c.preset;
  return std::nullopt;
}

}  // namespace

std::string shortestText(double value) {
  char text[32];
  auto [end, ec] = std::to_chars(text, text + sizeof text, value);
  return ec == std::errc() ? std::string(text, end) : std::to_string(value);
}

std::variant<SegmentationSource, std::string> resolveSegmentation(SegmentationRequest a,
                                                                  const char* command) {
  std::string casePreset;
  if (!a.caseDir.empty()) {
    if (auto bad = applyCase(a, casePreset)) return *bad;
  }
  if (!a.haveLower || !a.haveUpper) {
    return std::string(command) +
           " needs --lower and --upper (or --case DIR, whose case.json has them)";
  }
  const bool inMm = !a.seedsMm.empty();
  const auto& seedTexts = inMm ? a.seedsMm : a.seeds;
  if (seedTexts.size() != 3) {
    return std::string(command) +
           " needs three seeds (--seed i,j,k or --seed-mm x,y,z, three times); got " +
           std::to_string(seedTexts.size());
  }
  SegmentationSource out;
  std::string seeds;
  for (const auto& text : seedTexts) {
    bool good = false;
    if (inMm) {
      const auto parsed = parseDVec3List(text);
      good = parsed && parsed->size() == 1;
      if (good) out.seedsMm.push_back(parsed->front());
    } else {
      const auto parsed = parseIVec3List(text);
      good = parsed && parsed->size() == 1;
      if (good) out.seeds.push_back(parsed->front());
    }
    if (!good) return "bad seed '" + text + "': three numbers separated by commas";
    seeds += (seeds.empty() ? "" : ";") + text;
  }
  if (!(a.lower < a.upper)) {
    return "--lower (" + std::to_string(a.lower) + ") must be below --upper (" +
           std::to_string(a.upper) + ")";
  }
  std::error_code ec;
  if (!a.dicom.empty() && !fs::is_directory(a.dicom, ec)) return a.dicom + ": no such folder";
  const bool fromDicom = !a.dicom.empty();
  out.source = fromDicom ? a.dicom : a.volume;
  out.sourceStage = fromDicom ? "dicom" : "volume";
  out.sourceValues = {{"folder", a.dicom}, {"series", a.series}};
  if (!fromDicom) out.sourceValues = {{"file", a.volume}};
  out.levelsetValues = {{inMm ? "seeds_mm" : "seeds", seeds}};
  out.levelsetValues["lower"] = shortestText(a.lower);
  out.levelsetValues["upper"] = shortestText(a.upper);
  out.lower = a.lower;
  out.upper = a.upper;
  out.truth = a.truth;
  out.preset = casePreset;
  return out;
}

}  // namespace hes::pipeline
