hes_add_test(volume_stage_tests SOURCES VolumeStageTest.cpp LIBRARIES pipeline)
# The test loads the stage plugin from the build tree and runs the command.
add_dependencies(volume_stage_tests hes-pipeline hesplugin_volume_stage hesplugin_levelset_stage)
