#include "ItkVolume.h"

#include <itkMetaImageIOFactory.h>

#include <algorithm>

namespace hes_peers {

namespace {

template <class Image>
void setGeometry(Image& image, const hes::pipeline::VolumeGeometry& g) {
  typename Image::RegionType region;
  typename Image::SizeType size;
  typename Image::SpacingType spacing;
  typename Image::PointType origin;
  typename Image::DirectionType direction;
  for (unsigned a = 0; a < 3; ++a) {
    size[a] = itk::SizeValueType(g.dims[int(a)]);
    spacing[a] = g.spacing[int(a)];
    origin[a] = g.origin[int(a)];
    // glm is column-major: direction[column][row].
    for (unsigned c = 0; c < 3; ++c)
      direction(a, c) = g.direction[int(c)][int(a)];
  }
  region.SetSize(size);
  image.SetRegions(region);
  image.SetSpacing(spacing);
  image.SetOrigin(origin);
  image.SetDirection(direction);
  image.Allocate();
}

template <class Image, class T>
typename Image::Pointer convert(const hes::pipeline::Volume<T>& volume) {
  auto image = Image::New();
  setGeometry(*image, volume.geometry);
  std::copy(volume.voxels.begin(), volume.voxels.end(), image->GetBufferPointer());
  return image;
}

}  // namespace

ItkFloatImage::Pointer toItk(const hes::pipeline::ImageVolume& volume) {
  return convert<ItkFloatImage>(volume);
}

ItkLabelImage::Pointer toItk(const hes::pipeline::LabelVolume& volume) {
  return convert<ItkLabelImage>(volume);
}

hes::pipeline::VolumeGeometry geometryOf(const itk::ImageBase<3>& image) {
  hes::pipeline::VolumeGeometry g;
  const auto size = image.GetLargestPossibleRegion().GetSize();
  for (unsigned a = 0; a < 3; ++a) {
    g.dims[int(a)] = int(size[a]);
    g.spacing[int(a)] = image.GetSpacing()[a];
    g.origin[int(a)] = image.GetOrigin()[a];
    for (unsigned c = 0; c < 3; ++c)
      g.direction[int(c)][int(a)] = image.GetDirection()(a, c);
  }
  return g;
}

void registerMetaImageIO() {
  // Once: each call would add another factory to ITK's list.
  static const bool registered = [] {
    itk::MetaImageIOFactory::RegisterOneFactory();
    return true;
  }();
  (void)registered;
}

}  // namespace hes_peers
