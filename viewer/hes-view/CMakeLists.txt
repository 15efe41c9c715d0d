find_package(CLI11 REQUIRED)
add_executable(hes-view main.cpp OffscreenCommand.cpp FrameTimes.cpp ImageSize.cpp SceneFiles.cpp)
target_link_libraries(hes-view PRIVATE hes_render sg CLI11::CLI11)
install(TARGETS hes-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
