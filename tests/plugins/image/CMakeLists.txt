hes_add_test(image_tests
  SOURCES ImageRoundTripTest.cpp ImageBadInputTest.cpp ImageTestPatterns.cpp
  LIBRARIES hes_image_objects)
# The Registry and hes-conv tests load the built plugin.
add_dependencies(image_tests hesplugin_image hesplugin_png hes-conv)
