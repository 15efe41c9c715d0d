# hes_liver's job (pipeline/liver) on the phantom: its files, the case it writes run again, the
# mask against `hes-pipeline segment`, cancellation between and inside stages, bad inputs.
hes_add_test(liver_job_tests SOURCES LiverJobTest.cpp LIBRARIES hes_liver pipeline)
# The job loads the stage plugins from the build tree; the tests run the command as well.
add_dependencies(liver_job_tests hes-pipeline hesplugin_dicom_stage hesplugin_volume_stage
                 hesplugin_levelset_stage hesplugin_surface_stage hesplugin_scene_stage
                 hesplugin_smooth_stage hesplugin_decimate_stage hesplugin_uv_stage
                 hesplugin_texture_stage hesplugin_osgt hesplugin_ply hesplugin_image hesplugin_png)
