hes_add_plugin(osgt
  SOURCES
    OsgtGeometryReader.cpp
    OsgtGeometryWriter.cpp
    OsgtNames.cpp
    OsgtReadContext.cpp
    OsgtReader.cpp
    OsgtReaderWriter.cpp
    OsgtStateSetReader.cpp
    OsgtStateSetWriter.cpp
    OsgtTextWriter.cpp
    OsgtTokenizer.cpp
    OsgtWriter.cpp)
# The generator line carries exactly two tokens, as OpenSceneGraph's reader expects.
target_compile_definitions(hes_osgt_objects PRIVATE
  HES_OSGT_GENERATOR_VERSION="${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
