hes_add_test(ply_tests
  SOURCES
    PlyBadInputTest.cpp
    PlyOsgconvTest.cpp
    PlyReaderTest.cpp
    PlyTestFile.cpp
    PlyWriterTest.cpp
  LIBRARIES hes_ply_objects)
# The hes-conv cases run the real command with the real plugin.
add_dependencies(ply_tests hes-conv hesplugin_ply)
