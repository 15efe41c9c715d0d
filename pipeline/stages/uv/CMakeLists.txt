# Texture coordinates (issue 4, item 3): the HPM textured from matching tiles on the LPM; a
# library that the uv stage wraps.
add_library(hes_stage_uv_objects STATIC TextureCoordinates.cpp LowPolyTriangles.cpp
                                        TriangleGrid.cpp TileSymmetry.cpp UvMetrics.cpp
                                        TileFrames.cpp)
set_target_properties(hes_stage_uv_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_stage_uv_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hes_stage_uv_objects PUBLIC pipeline)

# The uv stage plugin, loaded by name through sg::Registry.
hes_add_plugin(uv_stage SOURCES UvStage.cpp LIBRARIES hes_stage_uv_objects)
