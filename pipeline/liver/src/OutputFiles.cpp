#include "liver/OutputFiles.h"

#include <cstdio>
#include <system_error>

#include "pipeline/io/MetaImage.h"
#include "pipeline/mesh/SurfaceMeshGeometry.h"

namespace hes::pipeline {

std::optional<sg::Diagnostic> saveOutput(const sg::ref_ptr<sg::Object>& object,
                                         const std::filesystem::path& file,
                                         sg::Registry& registry) {
  if (file.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) return sg::Diagnostic::inFile(file.string(), "cannot make its folder: " + ec.message());
  }
  if (const auto* mask = dynamic_cast<const LabelVolume*>(object.get())) {
    return writeMetaImage(*mask, file);
  }
  if (const auto* image = dynamic_cast<const ImageVolume*>(object.get())) {
    return writeMetaImage(*image, file);
  }
  if (const auto* mesh = dynamic_cast<const SurfaceMesh*>(object.get())) {
    auto written = registry.writeNode(*toGeometry(*mesh), file);
    if (!written.ok()) return written.error();
    return std::nullopt;
  }
  return sg::Diagnostic::inFile(file.string(), "nothing to write");
}

std::optional<std::string> checkWritable(const std::filesystem::path& file, DataType type,
                                         sg::Registry& registry) {
  const std::string extension = file.extension().string();
  if (type == DataType::SurfaceMesh) {
    const std::string bare = extension.empty() ? "" : extension.substr(1);
    if (!registry.findReaderWriter(bare, true, false)) {
      return file.string() + ": no mesh writer for '" + extension + "'";
    }
  } else if (extension != ".mha" && extension != ".mhd") {
    return file.string() + ": volumes are written as .mha or .mhd";
  }
  return std::nullopt;
}

std::optional<std::string> prepareKeepFolder(const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder, ec)) {
    return folder.string() + ": cannot make the --keep folder" +
           (ec ? ": " + ec.message() : std::string());
  }
  return std::nullopt;
}

std::optional<sg::Diagnostic> keepOutputs(const RunOutcome& outcome,
                                          const std::filesystem::path& folder,
                                          sg::Registry& registry,
                                          std::vector<std::filesystem::path>& written) {
  for (std::size_t n = 0; n < outcome.outputs.size() && n < outcome.stages.size(); ++n) {
    const bool mesh = dynamic_cast<const SurfaceMesh*>(outcome.outputs[n].get()) != nullptr;
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "%02zu-", n + 1);
    const auto file = folder / (prefix + outcome.stages[n].name + (mesh ? ".stl" : ".mha"));
    if (auto error = saveOutput(outcome.outputs[n], file, registry)) return error;
    written.push_back(file);
  }
  return std::nullopt;
}

void removeQuietly(const std::vector<std::filesystem::path>& files) {
  for (const auto& file : files) {
    std::error_code ec;
    std::filesystem::remove(file, ec);
  }
}

}  // namespace hes::pipeline
