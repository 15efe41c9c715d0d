hes_add_test(texture_tests SOURCES LiverTextureTest.cpp TileSymmetryTest.cpp TextureStageTest.cpp
             LIBRARIES hes_stage_texture_objects)
# The stage tests load the stage and the image plugin from the build tree.
add_dependencies(texture_tests hesplugin_texture_stage hesplugin_image hesplugin_png)
