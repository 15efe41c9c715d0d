# Decimation (issue 4, item 2): edge-collapse decimation to an exact triangle count, by squared
# edge length (the paper's) or by quadric error, and an optional relaxation of the result toward
# equilateral triangles on the input surface; a library that the decimate stage wraps.
add_library(hes_stage_decimate_objects STATIC EdgeCollapseDecimation.cpp CollapseQueue.cpp
                                              Quadric.cpp TriangleRelaxation.cpp)
set_target_properties(hes_stage_decimate_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_stage_decimate_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hes_stage_decimate_objects PUBLIC pipeline)

# The decimate stage plugin, loaded by name through sg::Registry.
hes_add_plugin(decimate_stage SOURCES DecimateStage.cpp LIBRARIES hes_stage_decimate_objects)
