#pragma once

#include <OpenImageIO/typedesc.h>

#include "sg/state/Image.h"

namespace hes::image {

// OpenImageIO's name for the pixel type of an sg::Image.
inline OIIO::TypeDesc oiioType(sg::PixelType type) {
  switch (type) {
    case sg::PixelType::UInt8:
      return OIIO::TypeDesc::UINT8;
    case sg::PixelType::UInt16:
      return OIIO::TypeDesc::UINT16;
    case sg::PixelType::Float32:
      return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::FLOAT;
}

}  // namespace hes::image
