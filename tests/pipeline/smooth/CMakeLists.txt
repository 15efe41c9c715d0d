hes_add_test(smooth_tests SOURCES MeshSmoothingTest.cpp DelaunayFlipsTest.cpp SmoothStageTest.cpp
                                  SmoothTestMeshes.cpp ../surface/TestShapes.cpp
             LIBRARIES hes_stage_smooth_objects hes_stage_surface_objects)
target_include_directories(smooth_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../surface)
# SmoothStageTest loads the plugin from the build tree.
add_dependencies(smooth_tests hesplugin_smooth_stage)

# 25 rounds on the real liver meshes (CHAOS MR, ircadb CT); built with the tests, run by hand.
add_executable(smooth_bench SmoothBench.cpp ../surface/TestShapes.cpp)
target_link_libraries(smooth_bench PRIVATE hes_stage_smooth_objects hes_stage_surface_objects
                                           hes_stage_dicom_objects)
target_include_directories(smooth_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../surface)
target_compile_definitions(smooth_bench PRIVATE HES_BENCH_SHARED_DATA="${HES_SHARED_DATA}")
