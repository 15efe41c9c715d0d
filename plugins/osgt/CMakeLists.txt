# Threads: the images a scene names are decoded on threads of their own (OsgtImageLoader).
find_package(Threads REQUIRED)
hes_add_plugin(osgt
  LIBRARIES Threads::Threads
  SOURCES
    OsgtGeometryReader.cpp
    OsgtGeometryWriter.cpp
    OsgtImageLoader.cpp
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
