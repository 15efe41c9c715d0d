hes_add_plugin(stl SOURCES
  StlReaderWriter.cpp
  StlReader.cpp
  StlAsciiReader.cpp
  StlBinaryReader.cpp
  StlMeshBuilder.cpp
  StlWriter.cpp
  StlSolids.cpp)
