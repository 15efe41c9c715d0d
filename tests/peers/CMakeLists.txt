# Peers for benchmarks and interoperability tests only, never linked into the product: ITK 5.2
# (libinsighttoolkit5-dev) and VTK 9.1 (libvtk9-dev). CI does not install them; each target
# builds only when its peer is found.

# ITK 5.2's itk_compiler_detection.h stops clang 14 with "Unsupported compiler"; the peers are
# built by the GCC build only (the sanitizer and fuzzer builds use clang).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(STATUS "Peer benchmark skipped: ITK 5.2's headers refuse ${CMAKE_CXX_COMPILER_ID}; "
                 "build with GCC")
  return()
endif()

# Debian's GDCM (an ITK dependency) lists tools that libgdcm-tools would install and reports
# each missing one; those status lines say nothing about the peers, so they are held back.
set(hes_saved_log_level "${CMAKE_MESSAGE_LOG_LEVEL}")
set(CMAKE_MESSAGE_LOG_LEVEL WARNING)
find_package(ITK QUIET COMPONENTS ITKCommon ITKIOImageBase ITKIOMeta ITKFastMarching
             ITKLevelSets ITKThresholding ITKQuadEdgeMesh ITKQuadEdgeMeshFiltering)
find_package(VTK QUIET COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore)
set(CMAKE_MESSAGE_LOG_LEVEL "${hes_saved_log_level}")

set(peers_missing "")
if(NOT ITK_FOUND)
  list(APPEND peers_missing "ITK (apt-get install libinsighttoolkit5-dev)")
endif()
if(NOT VTK_FOUND)
  list(APPEND peers_missing "VTK (apt-get install libvtk9-dev)")
endif()
if(peers_missing)
  list(JOIN peers_missing " and " peers_missing_text)
  message(STATUS "Peer benchmark skipped: ${peers_missing_text} not found "
                 "(pipeline_peer_bench needs both, the test itk_reads_hes_mha needs ITK)")
endif()

# ITK's headers are outside the compiler's system folders; include them as SYSTEM so that HES's
# -Werror does not turn their warnings into errors. ITK's own IO factory registration (its
# UseITK.cmake) is not used: the programs register the MetaImage IO themselves.
if(ITK_FOUND)
  add_library(hes_peer_itk INTERFACE)
  target_include_directories(hes_peer_itk SYSTEM INTERFACE ${ITK_INCLUDE_DIRS})
  target_link_libraries(hes_peer_itk INTERFACE ${ITK_LIBRARIES})

  # .mha and .mhd files HES writes open in ITK with the same grid and voxels, and back. As
  # hes_add_test, but every test's name starts with the program's, so that
  # `ctest -R itk_reads_hes_mha` runs them all.
  add_executable(itk_reads_hes_mha ItkReadsHesMhaTest.cpp ItkVolume.cpp)
  target_link_libraries(itk_reads_hes_mha PRIVATE sg GTest::gtest GTest::gtest_main
                                                  hes_test_support pipeline hes_peer_itk)
  gtest_discover_tests(itk_reads_hes_mha TEST_PREFIX itk_reads_hes_mha. DISCOVERY_TIMEOUT 60)
endif()

if(ITK_FOUND AND VTK_FOUND)
  find_package(nlohmann_json REQUIRED)
  # The same objects as tests/pipeline/levelset: HES's DICOM and MetaImage readers load a case.
  add_executable(pipeline_peer_bench PeerBenchMain.cpp PeerBench.cpp ItkVolume.cpp
                                     ItkThresholdLevelSet.cpp VtkFlyingEdges.cpp VtkThreading.cpp
                                     ../pipeline/levelset/SharedCase.cpp)
  target_include_directories(pipeline_peer_bench PRIVATE ../pipeline/levelset)
  target_link_libraries(pipeline_peer_bench PRIVATE
    hes_stage_levelset_objects hes_stage_surface_objects hes_stage_dicom_objects hes_phantom
    hes_test_support nlohmann_json::nlohmann_json hes_peer_itk ${VTK_LIBRARIES})
  # VTK 9.1's vtkSMPTools.h is not valid C++20 (constructors declared with template arguments).
  set_source_files_properties(VtkThreading.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
  vtk_module_autoinit(TARGETS pipeline_peer_bench MODULES ${VTK_LIBRARIES})
endif()

if(ITK_FOUND)
  # Smoothing and decimation against ITK's QuadEdgeMesh filters (issue 4's peers).
  add_executable(mesh_peer_bench MeshPeerBenchMain.cpp ItkMeshPeers.cpp)
  target_link_libraries(mesh_peer_bench PRIVATE hes_stage_smooth_objects hes_stage_decimate_objects
                                                hes_stage_surface_objects hes_peer_itk)
  target_compile_definitions(mesh_peer_bench PRIVATE HES_PEER_SHARED_DATA="${HES_SHARED_DATA}")
endif()
