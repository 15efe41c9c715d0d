# Threshold level set segmentation (issue 3, item 5): a library that the levelset stage wraps.
find_package(TBB REQUIRED)
add_library(hes_stage_levelset_objects STATIC ThresholdLevelSet.cpp DistanceTransform.cpp
                                              MaskOps.cpp ParallelFor.cpp GaussianSmoothing.cpp)
set_target_properties(hes_stage_levelset_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_stage_levelset_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hes_stage_levelset_objects PUBLIC pipeline PRIVATE TBB::tbb)

# The levelset stage plugin, loaded by name through sg::Registry.
hes_add_plugin(levelset_stage SOURCES LevelSetStage.cpp LIBRARIES hes_stage_levelset_objects)
