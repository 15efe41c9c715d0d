# The real liver's HPM comes from OpenMesh's own Decimater (header templates plus its Tools
# library), used here in the tests only; its LPM from the decimate stage's library.
hes_add_test(uv_tests SOURCES UvTest.cpp TileSymmetryTest.cpp UvStageTest.cpp UvLiverTest.cpp
                              IcoSphere.cpp LiverMeshes.cpp
             LIBRARIES hes_stage_uv_objects hes_stage_surface_objects hes_stage_decimate_objects
                       OpenMeshTools)
# The stage test loads the plugin from the build tree.
add_dependencies(uv_tests hesplugin_uv_stage)

# Both methods' timings and figures; built with the tests, run by hand (not by ctest).
add_executable(uv_bench UvBench.cpp IcoSphere.cpp LiverMeshes.cpp)
target_link_libraries(uv_bench PRIVATE hes_stage_uv_objects hes_stage_surface_objects
                                       hes_stage_decimate_objects OpenMeshTools)
target_compile_definitions(uv_bench PRIVATE HES_BENCH_SHARED_DATA="${HES_SHARED_DATA}")
