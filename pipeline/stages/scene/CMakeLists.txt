# The scene stage (issue 4, item 5): the textured HPM as Group > HapticNode > Geometry with the
# Cook-Torrance state set; a library that the stage wraps.
add_library(hes_stage_scene_objects STATIC LiverScene.cpp TexturedGeometry.cpp TangentFrames.cpp)
set_target_properties(hes_stage_scene_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_stage_scene_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hes_stage_scene_objects PUBLIC pipeline)

hes_add_plugin(scene_stage SOURCES SceneStage.cpp LIBRARIES hes_stage_scene_objects)
