#include "liver/ReferenceMask.h"

#include <system_error>

#include "pipeline/io/MetaImage.h"
#include "pipeline/stage/Runner.h"

namespace hes::pipeline {
namespace {

class SilentObserver : public RunObserver {
 public:
  void stageStarted(std::size_t, std::size_t, const std::string&) override {}
  void stageFinished(std::size_t, const std::string&, double, bool) override {}
};

}  // namespace

std::variant<sg::ref_ptr<LabelVolume>, sg::Diagnostic> readReferenceMask(
    const std::filesystem::path& path, sg::Registry& registry) {
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) return readLabelVolume(path);
  auto stage = loadStage(registry, "dicom");
  if (auto* error = std::get_if<sg::Diagnostic>(&stage)) return *error;
  SilentObserver silent;
  RunOutcome outcome =
      runChain({std::get<sg::ref_ptr<Stage>>(stage)}, {{{"folder", path.string()}}}, {}, silent);
  if (!outcome.ok()) return *outcome.error;
  const auto* image = dynamic_cast<const ImageVolume*>(outcome.outputs.back().get());
  if (!image) return sg::Diagnostic::inFile(path.string(), "no mask volume read");
  auto mask = LabelVolume::create(image->geometry, std::uint8_t(0));
  for (std::size_t n = 0; n < image->voxels.size(); ++n)
    mask->voxels[n] = image->voxels[n] != 0.0f;
  return mask;
}

}  // namespace hes::pipeline
