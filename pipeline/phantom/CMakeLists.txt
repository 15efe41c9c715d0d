# The bundled default case (issue 3, item 4): a synthetic abdominal MR series with its liver
# mask, written as the shared cases are.
find_package(DCMTK REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED)
add_library(hes_phantom STATIC PhantomGenerator.cpp PhantomWriter.cpp)
set_target_properties(hes_phantom PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_phantom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hes_phantom PUBLIC pipeline
                      PRIVATE DCMTK::dcmdata DCMTK::oflog nlohmann_json::nlohmann_json)

add_executable(hes-make-phantom MakePhantomMain.cpp)
target_link_libraries(hes-make-phantom PRIVATE hes_phantom)
