# hes-pipeline: lists the stage plugins, runs presets and the segment command (issue 3, item 7),
# and writes the phantom case (item 4).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# The liver command is a caller of hes_liver (pipeline/liver), which the viewer runs too.
add_executable(hes-pipeline main.cpp PipelineCommands.cpp TerminalProgress.cpp LiverCommand.cpp)
target_link_libraries(hes-pipeline PRIVATE hes_liver pipeline sg hes_phantom CLI11::CLI11
                                           nlohmann_json::nlohmann_json)
# The version goes into every run report.
target_compile_definitions(hes-pipeline PRIVATE HES_VERSION="${PROJECT_VERSION}")
install(TARGETS hes-pipeline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The presets go beside the bundled data: share/hes/presets/.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/pipeline/presets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hes/presets
        FILES_MATCHING PATTERN "*.json" PATTERN "*.md")
