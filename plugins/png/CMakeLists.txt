# PNG through libpng alone: OpenImageIO (the image plugin) brings about 260 libraries into the
# process, which cost a scene with textures a third of a second before its first pixel.
find_package(PNG REQUIRED)
# The codec without the plugin's entry point, so that a test can link it beside another
# plugin's objects (hes_image_objects, to compare with OpenImageIO) without two descriptors.
add_library(hes_png_codec STATIC PngReader.cpp PngWriter.cpp PngChunks.cpp)
set_target_properties(hes_png_codec PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_png_codec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hes_png_codec PUBLIC sg PRIVATE PNG::PNG)
hes_add_plugin(png SOURCES PngReaderWriter.cpp LIBRARIES hes_png_codec)
