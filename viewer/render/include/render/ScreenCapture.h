#pragma once

#include "sg/core/ref_ptr.h"
#include "sg/state/Image.h"

namespace hes::render {

// The window's back buffer (the default framebuffer of the current context) as an RGB image,
// top row first: what a screenshot takes, read before the buffers are swapped.
sg::ref_ptr<sg::Image> captureBackBuffer(int width, int height);

}  // namespace hes::render
