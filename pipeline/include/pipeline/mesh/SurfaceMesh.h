#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "sg/core/Inherit.h"
#include "sg/core/Object.h"

namespace hes::pipeline {

// Double-precision points in patient millimetres; normals and texture coordinates optional.
struct SurfaceTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  using TexCoord2D = OpenMesh::Vec2f;
  VertexAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<SurfaceTraits>;

// A triangle surface passed between stages (OpenMesh's half-edge structure).
class SurfaceMesh : public sg::Inherit<sg::Object, SurfaceMesh> {
 public:
  TriMesh mesh;
};

}  // namespace hes::pipeline
