#include "ClinicFlow.h"

#include "liver/CaseFile.h"
#include "pipeline/stage/Runner.h"

namespace hes {
namespace {

struct SilentProgress : pipeline::ProgressSink {
  void progress(double) override {}
};

}  // namespace

std::unique_ptr<ClinicFlow> ClinicFlow::open(sg::Registry& registry, ClinicRequest request,
                                             std::ostream& err) {
  std::unique_ptr<ClinicFlow> flow(new ClinicFlow());
  seeds::SeedPickingOptions options;
  if (!request.caseDir.empty()) {
    auto read = pipeline::readCaseFile(request.caseDir);
    if (auto* why = std::get_if<sg::Diagnostic>(&read)) {
      err << "hes-view: " << why->format() << "\n";
      return nullptr;
    }
    const pipeline::CaseFile& file = std::get<pipeline::CaseFile>(read);
    // A run's own case.json may name a MetaImage volume; the shared cases name DICOM folders.
    std::error_code ec;
    if (std::filesystem::is_regular_file(file.series, ec))
      request.volume = file.series.string();
    else
      request.dicom = file.series.string();
    if (request.preset.empty() && !file.preset.empty()) request.preset = file.preset;
    // What the command line gives wins over the case's choice.
    if (request.seeds.empty()) request.seeds = file.seeds;
    if (!request.lower) request.lower = file.lower;
    if (!request.upper) request.upper = file.upper;
  }
  if (!request.dicom.empty()) {
    flow->sourceStage_ = "dicom";
    flow->sourceValues_ = {{"folder", request.dicom}, {"series", request.series}};
    flow->sourcePath_ = request.dicom;
  } else {
    flow->sourceStage_ = "volume";
    flow->sourceValues_ = {{"file", request.volume}};
    flow->sourcePath_ = request.volume;
  }
  auto loaded = pipeline::loadStage(registry, flow->sourceStage_);
  if (auto* why = std::get_if<sg::Diagnostic>(&loaded)) {
    err << "hes-view: " << why->format() << "\n";
    return nullptr;
  }
  pipeline::Stage& stage = *std::get<sg::ref_ptr<pipeline::Stage>>(loaded);
  auto values = stage.resolve(flow->sourceValues_);
  if (auto* why = std::get_if<sg::Diagnostic>(&values)) {
    err << "hes-view: " << why->format() << "\n";
    return nullptr;
  }
  SilentProgress silent;
  pipeline::StageResult result = stage.run({}, std::get<pipeline::ParameterValues>(values), silent);
  if (!result.ok()) {
    err << "hes-view: "
        << (result.error ? result.error->format() : flow->sourcePath_ + ": nothing read") << "\n";
    return nullptr;
  }
  flow->volume_ =
      sg::ref_ptr<pipeline::ImageVolume>(dynamic_cast<pipeline::ImageVolume*>(result.output.get()));
  if (!flow->volume_) {
    err << "hes-view: " << flow->sourcePath_ << ": not an image volume\n";
    return nullptr;
  }
  for (const glm::ivec3& seed : request.seeds) {
    if (!flow->volume_->geometry.contains(seed)) {
      err << "hes-view: the seed " << seed.x << "," << seed.y << "," << seed.z
          << " lies outside the series (" << flow->volume_->geometry.dims.x << " x "
          << flow->volume_->geometry.dims.y << " x " << flow->volume_->geometry.dims.z << ")\n";
      return nullptr;
    }
  }
  options.seeds = request.seeds;
  options.lower = request.lower;
  options.upper = request.upper;
  flow->view_ = std::make_unique<seeds::SeedPickingView>(
      sg::ref_ptr<const pipeline::ImageVolume>(flow->volume_.get()), options);
  flow->request_ = std::move(request);
  return flow;
}

liver::LiverJobInput ClinicFlow::jobInput() const {
  liver::LiverJobInput input;
  input.sourceStage = sourceStage_;
  input.sourceValues = sourceValues_;
  input.sourcePath = sourcePath_;
  input.seeds = view_->seeds();
  input.lower = view_->lower();
  input.upper = view_->upper();
  input.preset = request_.preset.empty() ? "paper" : request_.preset;
  input.program = request_.program;
  input.out = request_.out;
  return input;
}

bool ClinicFlow::start(std::string& why) {
  if (job_.running()) {
    why = "A run is going: Esc cancels it";
    return false;
  }
  if (!view_->ready(why)) return false;
  job_.start(jobInput());
  return true;
}

}  // namespace hes
