// Compiled as C++17 (see CMakeLists.txt): VTK 9.1's vtkSMPTools.h declares constructors with
// template arguments, which C++20 no longer accepts.
#include <vtkSMPTools.h>
#include <vtkVersion.h>

#include <string>

#include "VtkFlyingEdges.h"

namespace hes_peers {

std::string vtkThreading() {
  return std::string("VTK ") + vtkVersion::GetVTKVersion() + ", SMP backend " +
         vtkSMPTools::GetBackend() + ", " +
         std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()) + " threads";
}

}  // namespace hes_peers
