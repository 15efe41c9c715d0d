find_package(nlohmann_json REQUIRED)
# MaskComparisonTest calls the command's own comparison and case.json code directly: they live
# in hes_liver (pipeline/liver) now; its folder on the include path keeps the test's includes.
hes_add_test(pipeline_stage_tests
  SOURCES StageRunnerTest.cpp StageGraphTest.cpp HesPipelineCommandTest.cpp
          HesPipelineOptionsTest.cpp HesPipelineLiverTest.cpp MaskComparisonTest.cpp
  LIBRARIES hes_liver pipeline nlohmann_json::nlohmann_json)
target_include_directories(pipeline_stage_tests PRIVATE
                           ${PROJECT_SOURCE_DIR}/pipeline/liver/include/liver)
# The tests load the stage plugins from the build tree and run the command.
add_dependencies(pipeline_stage_tests hes-pipeline hesplugin_dicom_stage hesplugin_volume_stage
                 hesplugin_levelset_stage hesplugin_surface_stage hesplugin_scene_stage hesplugin_stl
                 hesplugin_smooth_stage hesplugin_decimate_stage hesplugin_uv_stage
                 hesplugin_texture_stage hesplugin_osgt hesplugin_ply hesplugin_image hesplugin_png)

# segment refusing bad DICOM folders and volumes; reads SeriesInstanceUIDs with DCMTK to check
# that the two-series error lists both.
find_package(DCMTK REQUIRED CONFIG)
hes_add_test(segment_bad_input_tests SOURCES SegmentBadInputTest.cpp
             LIBRARIES pipeline DCMTK::dcmdata)
add_dependencies(segment_bad_input_tests hes-pipeline hesplugin_dicom_stage hesplugin_volume_stage
                 hesplugin_levelset_stage hesplugin_surface_stage hesplugin_scene_stage hesplugin_stl
                 hesplugin_smooth_stage hesplugin_decimate_stage hesplugin_uv_stage
                 hesplugin_texture_stage hesplugin_osgt hesplugin_ply hesplugin_image hesplugin_png)
