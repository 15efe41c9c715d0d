find_package(CLI11 REQUIRED)
find_package(glfw3 REQUIRED)
add_executable(hes-view main.cpp OffscreenCommand.cpp FrameTimes.cpp ImageSize.cpp SceneFiles.cpp
                        GlfwWindow.cpp WindowViewer.cpp WindowCommand.cpp HapticSession.cpp
                        HapticCursor.cpp ClinicFlow.cpp LiverJobThread.cpp OffscreenSlices.cpp
                        OffscreenGl.cpp)
target_link_libraries(hes-view PRIVATE hes_render hes_interact hes_seeds hes_liver pipeline sg
                                       CLI11::CLI11 glfw)
install(TARGETS hes-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
