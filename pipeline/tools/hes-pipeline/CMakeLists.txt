# hes-pipeline: lists the stage plugins, runs presets and the segment command (issue 3, item 7),
# and writes the phantom case (item 4).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(hes-pipeline main.cpp PipelineCommands.cpp TerminalProgress.cpp OutputFiles.cpp
                            CaseFile.cpp MaskComparison.cpp LiverCommand.cpp LiverPreset.cpp)
target_link_libraries(hes-pipeline PRIVATE pipeline sg hes_phantom CLI11::CLI11
                                           nlohmann_json::nlohmann_json)
# The version goes into every run report.
target_compile_definitions(hes-pipeline PRIVATE HES_VERSION="${PROJECT_VERSION}"
                           HES_SOURCE_PRESETS="${PROJECT_SOURCE_DIR}/pipeline/presets")
install(TARGETS hes-pipeline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The presets go beside the bundled data: share/hes/presets/.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/pipeline/presets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hes/presets
        FILES_MATCHING PATTERN "*.json" PATTERN "*.md")
