#include "ItkMeshPeers.h"

#include <itkQuadEdgeMesh.h>
#include <itkQuadEdgeMeshDecimationCriteria.h>
#include <itkQuadEdgeMeshParamMatrixCoefficients.h>
#include <itkSmoothingQuadEdgeMeshFilter.h>
#include <itkSquaredEdgeLengthDecimationQuadEdgeMeshFilter.h>

#include <chrono>

namespace hes_peers {

namespace {

using MeshType = itk::QuadEdgeMesh<double, 3>;

MeshType::Pointer toItk(const hes::pipeline::TriMesh& mesh) {
  auto out = MeshType::New();
  for (auto v : mesh.vertices()) {
    MeshType::PointType p;
    const auto& q = mesh.point(v);
    p[0] = q[0];
    p[1] = q[1];
    p[2] = q[2];
    out->SetPoint(MeshType::PointIdentifier(v.idx()), p);
  }
  for (auto f : mesh.faces()) {
    std::vector<MeshType::PointIdentifier> ids;
    for (auto v : mesh.fv_range(f))
      ids.push_back(MeshType::PointIdentifier(v.idx()));
    out->AddFaceTriangle(ids[0], ids[1], ids[2]);
  }
  return out;
}

double volumeMl(MeshType* mesh) {
  double volume = 0.0;
  for (auto cell = mesh->GetCells()->Begin(); cell != mesh->GetCells()->End(); ++cell) {
    if (cell.Value()->GetNumberOfPoints() != 3) continue;
    auto ids = cell.Value()->GetPointIds();
    const auto a = mesh->GetPoint(ids[0]), b = mesh->GetPoint(ids[1]), c = mesh->GetPoint(ids[2]);
    volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
               a[2] * (b[0] * c[1] - b[1] * c[0])) /
              6.0;
  }
  return volume / 1000.0;
}

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

ItkMeshResult runItkSmoothing(const hes::pipeline::TriMesh& mesh, unsigned rounds,
                              double relaxation, bool delaunay) {
  ItkMeshResult result;
  try {
    auto input = toItk(mesh);
    using Filter = itk::SmoothingQuadEdgeMeshFilter<MeshType, MeshType>;
    itk::OnesMatrixCoefficients<MeshType> coefficients;
    auto filter = Filter::New();
    filter->SetInput(input);
    filter->SetNumberOfIterations(rounds);
    filter->SetRelaxationFactor(relaxation);
    filter->SetDelaunayConforming(delaunay);
    filter->SetCoefficientsMethod(&coefficients);
    const auto start = std::chrono::steady_clock::now();
    filter->Update();
    result.ms = msSince(start);
    result.faces = filter->GetOutput()->GetNumberOfFaces();
    result.volumeMl = volumeMl(filter->GetOutput());
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  return result;
}

ItkMeshResult runItkSquaredEdgeDecimation(const hes::pipeline::TriMesh& mesh, std::size_t faces) {
  ItkMeshResult result;
  try {
    auto input = toItk(mesh);
    using Criterion = itk::NumberOfFacesCriterion<MeshType>;
    using Filter =
        itk::SquaredEdgeLengthDecimationQuadEdgeMeshFilter<MeshType, MeshType, Criterion>;
    auto criterion = Criterion::New();
    criterion->SetTopologicalChange(false);
    criterion->SetNumberOfElements(faces);
    auto filter = Filter::New();
    filter->SetInput(input);
    filter->SetCriterion(criterion);
    const auto start = std::chrono::steady_clock::now();
    filter->Update();
    result.ms = msSince(start);
    result.faces = filter->GetOutput()->GetNumberOfFaces();
    result.volumeMl = volumeMl(filter->GetOutput());
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  return result;
}

}  // namespace hes_peers
