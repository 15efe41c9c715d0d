#pragma once

// HES volumes to ITK images and back, geometry included: ITK's physical point is
// origin + Direction * (spacing * index), as VolumeGeometry's, and both store i fastest.

#include <itkImage.h>

#include "pipeline/volume/Volume.h"

namespace hes_peers {

using ItkFloatImage = itk::Image<float, 3>;
using ItkLabelImage = itk::Image<unsigned char, 3>;

ItkFloatImage::Pointer toItk(const hes::pipeline::ImageVolume& volume);
ItkLabelImage::Pointer toItk(const hes::pipeline::LabelVolume& volume);

// The image's grid as a VolumeGeometry (ITK's region is assumed to start at index 0).
hes::pipeline::VolumeGeometry geometryOf(const itk::ImageBase<3>& image);

// Registers ITK's MetaImage reader and writer (normally done by UseITK.cmake's generated code).
void registerMetaImageIO();

}  // namespace hes_peers
