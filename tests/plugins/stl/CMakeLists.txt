hes_add_test(stl_tests
  SOURCES StlReaderTest.cpp StlWriterTest.cpp StlBadInputTest.cpp StlTestFiles.cpp
  LIBRARIES hes_stl_objects)
# The Registry and hes-conv tests load the built plugin.
add_dependencies(stl_tests hesplugin_stl hes-conv)
