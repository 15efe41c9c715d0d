#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/stage/Runner.h"
#include "sg/io/Registry.h"

namespace hes::pipeline {

// A stage's output to the file its extension names: volumes as MetaImage, meshes through the
// registry's writers. Both write through a temporary sibling, so a failure leaves no file. A
// missing parent folder is made.
std::optional<sg::Diagnostic> saveOutput(const sg::ref_ptr<sg::Object>& object,
                                         const std::filesystem::path& file, sg::Registry& registry);

// Refuses an output whose format nothing writes before a long run, not after it.
std::optional<std::string> checkWritable(const std::filesystem::path& file, DataType type,
                                         sg::Registry& registry);

// The --keep folder, made before the run so that a bad one is refused before any stage runs.
std::optional<std::string> prepareKeepFolder(const std::filesystem::path& folder);

// Every stage's output into `folder` as NN-stage.mha (volumes) or NN-stage.stl (meshes), NN the
// stage's place in the chain from 01, for a look at the intermediates in ITK-SNAP or 3D Slicer.
// Appends each file written to `written`.
std::optional<sg::Diagnostic> keepOutputs(const RunOutcome& outcome,
                                          const std::filesystem::path& folder,
                                          sg::Registry& registry,
                                          std::vector<std::filesystem::path>& written);

void removeQuietly(const std::vector<std::filesystem::path>& files);

}  // namespace hes::pipeline
