# The liver texture (issue 4, item 4): a procedural lobule pattern with the tile group's
# symmetry, and the user's own texture files; a library that the texture stage wraps.
find_package(Threads REQUIRED)
add_library(hes_stage_texture_objects STATIC LiverTexture.cpp LobulePoints.cpp SmoothField.cpp
                                             TileSymmetry.cpp TextureFiles.cpp)
set_target_properties(hes_stage_texture_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_stage_texture_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hes_stage_texture_objects PUBLIC pipeline PRIVATE Threads::Threads)
# The per-texel pattern is the whole cost of the stage.
set_source_files_properties(LiverTexture.cpp PROPERTIES
                            COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")

# The texture stage plugin, loaded by name through sg::Registry.
hes_add_plugin(texture_stage SOURCES TextureStage.cpp LIBRARIES hes_stage_texture_objects)

# Writes the generated pair as PNGs, to look at.
add_executable(hes-texture HesTextureTool.cpp)
target_link_libraries(hes-texture PRIVATE hes_stage_texture_objects)
