#include "VtkFlyingEdges.h"

#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <chrono>

namespace hes_peers {

VtkSurfaceResult runVtkFlyingEdges(const hes::pipeline::LabelVolume& mask, double isoValue) {
  const auto& g = mask.geometry;
  vtkNew<vtkImageData> image;
  image->SetDimensions(g.dims.x, g.dims.y, g.dims.z);
  image->SetSpacing(g.spacing.x, g.spacing.y, g.spacing.z);
  image->SetOrigin(g.origin.x, g.origin.y, g.origin.z);
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetName("mask");
  scalars->SetNumberOfTuples(vtkIdType(mask.voxels.size()));
  std::copy(mask.voxels.begin(), mask.voxels.end(), scalars->GetPointer(0));
  image->GetPointData()->SetScalars(scalars);

  vtkNew<vtkFlyingEdges3D> flyingEdges;
  flyingEdges->SetInputData(image);
  flyingEdges->SetValue(0, isoValue);
  flyingEdges->ComputeNormalsOff();
  flyingEdges->ComputeGradientsOff();
  flyingEdges->ComputeScalarsOff();
  const auto start = std::chrono::steady_clock::now();
  flyingEdges->Update();
  VtkSurfaceResult result;
  result.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  result.triangles = std::size_t(flyingEdges->GetOutput()->GetNumberOfPolys());
  result.points = std::size_t(flyingEdges->GetOutput()->GetNumberOfPoints());
  return result;
}

}  // namespace hes_peers
