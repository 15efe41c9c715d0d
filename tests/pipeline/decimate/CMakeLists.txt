hes_add_test(decimate_tests SOURCES EdgeCollapseDecimationTest.cpp DecimateStageTest.cpp
                                    TriangleRelaxationTest.cpp DecimateTestMeshes.cpp
                                    ../surface/TestShapes.cpp
             LIBRARIES hes_stage_decimate_objects hes_stage_surface_objects)
target_include_directories(decimate_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../surface)
# DecimateStageTest loads the plugin from the build tree.
add_dependencies(decimate_tests hesplugin_decimate_stage)

# Timings against OpenMesh's own Decimater; built with the tests, run by hand (not by ctest).
add_executable(decimate_bench DecimateBench.cpp DecimateTestMeshes.cpp ../surface/TestShapes.cpp)
target_include_directories(decimate_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../surface)
target_link_libraries(decimate_bench PRIVATE hes_stage_decimate_objects hes_stage_surface_objects
                                             hes_stage_dicom_objects)
target_compile_definitions(decimate_bench PRIVATE HES_BENCH_SHARED_DATA="${HES_SHARED_DATA}")
# libopenmesh-dev ships OpenMeshTools (the Decimater); without it the bench times HES alone.
find_package(OpenMesh QUIET)
if(TARGET OpenMeshTools)
  target_link_libraries(decimate_bench PRIVATE OpenMeshTools)
  target_compile_definitions(decimate_bench PRIVATE HES_HAVE_OPENMESH_TOOLS)
endif()
