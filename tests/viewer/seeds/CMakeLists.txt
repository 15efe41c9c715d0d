# The seed-picking view (viewer/seeds): layout, histogram and controller without GL; the drawn
# view (and the renderer's re-upload of a changed image) through EGL surfaceless, skipping where
# there is none. HES_TEST_IMAGE_DIR keeps the frames (they go to /tmp otherwise).
hes_add_test(seeds_tests
  SOURCES SliceLayoutTest.cpp IntensityHistogramTest.cpp SeedPickingViewTest.cpp
          SyntheticVolumes.cpp
  LIBRARIES hes_seeds)

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(nlohmann_json REQUIRED)
hes_add_test(seeds_render_tests
  SOURCES SeedPickingRenderTest.cpp TextureRevisionTest.cpp GlTestContext.cpp SyntheticVolumes.cpp
  LIBRARIES hes_seeds hes_render hes_stage_dicom_objects PkgConfig::EPOXY
            nlohmann_json::nlohmann_json)
# The frames are written as PNG through the png plugin.
add_dependencies(seeds_render_tests hesplugin_png)
