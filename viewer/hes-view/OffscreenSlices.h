#pragma once

#include <ostream>
#include <string>

#include "ClinicFlow.h"
#include "ImageSize.h"
#include "sg/io/Registry.h"

namespace hes {

// hes-view --dicom/--volume/--case with --offscreen: the seed view (the three slices with the
// seeds and the threshold window) drawn into an offscreen framebuffer and written to `output`,
// for a machine with no display and for the user guide's pictures. With `run`, the pipeline
// then runs on that choice (progress on `err`), as Enter does in the window.
struct OffscreenSlicesRequest {
  ClinicRequest clinic;
  ImageSize size{1280, 720};
  std::string output;  // the picture of the slices; empty: none
  bool run = false;
};

int runOffscreenSlices(sg::Registry& registry, const OffscreenSlicesRequest& request,
                       std::ostream& out, std::ostream& err);

}  // namespace hes
