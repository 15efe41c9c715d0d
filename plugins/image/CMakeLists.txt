# pkg-config rather than OpenImageIO's CMake package: that one needs openimageio-tools and names an
# opencv4 include folder that does not exist (ENVIRONMENT.md). GLOBAL so that tests and the
# pipeline, which link hes_image_objects from other folders, see the imported target too.
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::OIIO)
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO)
endif()
hes_add_plugin(image SOURCES
  ImageReaderWriter.cpp
  ImageFileReader.cpp
  ImageFileWriter.cpp
  LIBRARIES PkgConfig::OIIO)
