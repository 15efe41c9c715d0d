find_package(CLI11 REQUIRED)
add_executable(hes-conv main.cpp ConvertCommand.cpp FormatList.cpp)
target_link_libraries(hes-conv PRIVATE sg CLI11::CLI11)
install(TARGETS hes-conv RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
