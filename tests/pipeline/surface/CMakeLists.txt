hes_add_test(surface_tests SOURCES SurfaceExtractionTest.cpp
                                   MarchingCubesTableTest.cpp GaussianSmoothingTest.cpp
                                   FlyingEdgesTest.cpp
                                   TestShapes.cpp
             LIBRARIES hes_stage_surface_objects)

# Timings on liver-sized masks; built with the tests, run by hand (not by ctest).
add_executable(surface_bench SurfaceBench.cpp TestShapes.cpp)
target_link_libraries(surface_bench PRIVATE hes_stage_surface_objects)
target_compile_definitions(surface_bench PRIVATE
                           HES_BENCH_SHARED_DATA="${HES_SHARED_DATA}")
