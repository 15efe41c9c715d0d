find_package(nlohmann_json REQUIRED)
hes_add_test(pipeline_stage_tests
  SOURCES StageRunnerTest.cpp HesPipelineCommandTest.cpp
  LIBRARIES pipeline nlohmann_json::nlohmann_json)
# The tests load the stage plugins from the build tree and run the command.
add_dependencies(pipeline_stage_tests hes-pipeline hesplugin_dicom_stage hesplugin_levelset_stage
                 hesplugin_surface_stage hesplugin_stl)
