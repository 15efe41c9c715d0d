# hes-pipeline: lists the stage plugins, runs presets and the segment command (issue 3, item 7).
find_package(CLI11 REQUIRED)
add_executable(hes-pipeline main.cpp PipelineCommands.cpp TerminalProgress.cpp)
target_link_libraries(hes-pipeline PRIVATE pipeline sg CLI11::CLI11)
# The version goes into every run report.
target_compile_definitions(hes-pipeline PRIVATE HES_VERSION="${PROJECT_VERSION}")
install(TARGETS hes-pipeline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
