# Mesh smoothing (issue 4, item 1): the paper's Laplacian (equation 1) or Taubin's lambda|mu,
# with Delaunay-conforming edge flips after every round; a library that the smooth stage wraps.
find_package(TBB REQUIRED)
add_library(hes_stage_smooth_objects STATIC MeshSmoothing.cpp LaplacianStep.cpp EdgeQuads.cpp
                                            VertexNeighbours.cpp DelaunayFlips.cpp
                                            MeshQuality.cpp ParallelRange.cpp)
set_target_properties(hes_stage_smooth_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_stage_smooth_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hes_stage_smooth_objects PUBLIC pipeline PRIVATE TBB::tbb)
# The per-vertex and per-edge loops run 25 times over up to 1.2 million half-edges.
set_source_files_properties(LaplacianStep.cpp DelaunayFlips.cpp VertexNeighbours.cpp MeshQuality.cpp
                            EdgeQuads.cpp PROPERTIES
                            COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")

# The smooth stage plugin, loaded by name through sg::Registry.
hes_add_plugin(smooth_stage SOURCES SmoothStage.cpp LIBRARIES hes_stage_smooth_objects)
