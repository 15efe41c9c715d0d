# Surface extraction (issue 3, item 6): marching cubes in the manner of flying edges on a label
# volume, optionally smoothed first; a library that the surface stage wraps.
find_package(TBB REQUIRED)
add_library(hes_stage_surface_objects STATIC SurfaceExtraction.cpp FlyingEdges.cpp
                                             FlyingEdgesCases.cpp MarchingCubesTable.cpp
                                             GaussianSmoothing.cpp)
set_target_properties(hes_stage_surface_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_stage_surface_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hes_stage_surface_objects PUBLIC pipeline PUBLIC TBB::tbbmalloc PRIVATE TBB::tbb)
# The inner loops (blur taps, row scans, the cubes) need GCC's full vectoriser, which -O2 leaves cheap.
set_source_files_properties(GaussianSmoothing.cpp FlyingEdges.cpp SurfaceExtraction.cpp PROPERTIES
                            COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")

# The surface stage plugin, loaded by name through sg::Registry.
hes_add_plugin(surface_stage SOURCES SurfaceStage.cpp LIBRARIES hes_stage_surface_objects)
