# hes_png_codec (not hes_png_objects) beside hes_image_objects: each plugin's objects define the
# plugin entry point, the codec does not. libpng itself writes the odd layouts (palettes, 1-bit
# grey, tRNS, interlacing) that the plugin's writer never makes but its reader must take.
find_package(PNG REQUIRED)
hes_add_test(png_tests
  SOURCES PngRoundTripTest.cpp PngBadInputTest.cpp PngMatchesOiioTest.cpp PngTestFiles.cpp
  LIBRARIES hes_png_codec hes_image_objects PNG::PNG)
# The Registry and hes-conv tests load the built plugins.
add_dependencies(png_tests hesplugin_png hesplugin_image hes-conv)
