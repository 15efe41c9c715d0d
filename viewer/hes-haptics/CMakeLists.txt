find_package(CLI11 REQUIRED)
add_executable(hes-haptics main.cpp HapticBench.cpp PokeScript.cpp)
target_link_libraries(hes-haptics PRIVATE sg CLI11::CLI11)
install(TARGETS hes-haptics RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
