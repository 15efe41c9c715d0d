#pragma once

#include <array>
#include <glm/glm.hpp>
#include <vector>

#include "pipeline/volume/Volume.h"
#include "seeds/SliceOrientation.h"
#include "sg/core/ref_ptr.h"
#include "sg/math/BoundingBox.h"
#include "sg/nodes/Geometry.h"
#include "sg/nodes/Group.h"
#include "sg/state/Image.h"

namespace hes::seeds {

// How a slice's voxels are coloured.
struct SlicePaint {
  double window = 1.0;  // grey from level - window/2 (black) to level + window/2 (white)
  double level = 0.5;
  bool tint = true;  // voxels in [lower, upper] blended with tintColour by its alpha
  double lower = 0.0;
  double upper = 0.0;
  glm::vec4 tintColour{1.0f, 0.25f, 0.1f, 0.45f};
  std::vector<glm::ivec3> seeds;  // a seed on the slice colours its voxel with seedColour
};

// The colour of seed n (0, 1, 2: yellow, cyan, magenta): none of them the tint's.
glm::vec4 seedColour(std::size_t n);

// The three slices in the scene graph: a group of three textured quads in patient mm, each an
// sg::Geometry whose state set draws its RGBA image on unit 0 with shaders/slice.*; paint()
// rewrites an image on the CPU and bumps its revision so that the renderer uploads it again.
// The quad of a slice spans the voxels' outer faces in its plane, at the voxel centres' depth.
class SliceScene {
 public:
  explicit SliceScene(const pipeline::VolumeGeometry& geometry);

  const sg::ref_ptr<sg::Group>& root() const { return root_; }
  const sg::Geometry& quad(SliceAxis axis) const { return *quads_[int(axis)]; }
  const sg::ref_ptr<sg::Geometry>& quadNode(SliceAxis axis) const { return quads_[int(axis)]; }
  const sg::Image& image(SliceAxis axis) const { return *images_[int(axis)]; }
  const SliceOrientation& orientation(SliceAxis axis) const { return orientations_[int(axis)]; }
  // Box of the whole volume (voxel outer faces) in patient mm.
  const sg::BoundingBox& volumeBound() const { return bound_; }

  // Moves a quad to a slice.
  void place(SliceAxis axis, int slice);
  // Repaints the image of a slice from the volume's voxels.
  void paint(const pipeline::ImageVolume& volume, SliceAxis axis, int slice,
             const SlicePaint& paint);

 private:
  pipeline::VolumeGeometry geometry_;
  std::array<SliceOrientation, 3> orientations_;
  sg::ref_ptr<sg::Group> root_;
  std::array<sg::ref_ptr<sg::Geometry>, 3> quads_;
  std::array<sg::ref_ptr<sg::Image>, 3> images_;
  sg::BoundingBox bound_;
};

}  // namespace hes::seeds
