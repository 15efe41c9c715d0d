#pragma once

#include <filesystem>
#include <variant>

#include "pipeline/volume/Volume.h"
#include "sg/io/Diagnostic.h"
#include "sg/io/Registry.h"

namespace hes::pipeline {

// A reference mask: a MetaImage, or a DICOM series of a mask (IRCADb's 0/255 slices) read
// through the dicom stage, every non-zero voxel inside.
std::variant<sg::ref_ptr<LabelVolume>, sg::Diagnostic> readReferenceMask(
    const std::filesystem::path& path, sg::Registry& registry);

}  // namespace hes::pipeline
