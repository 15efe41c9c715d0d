# libpipeline: volume and mesh types (and, with the Pipeline issues, the stage interface and the
# runner); one folder per stage under stages/.
find_package(OpenMesh REQUIRED)
file(GLOB_RECURSE pipeline_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pipeline SHARED ${pipeline_sources})
add_library(HES::pipeline ALIAS pipeline)
target_include_directories(pipeline PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# OpenMesh's headers are not warning-clean under -Wpedantic; they are someone else's code.
target_include_directories(pipeline SYSTEM PUBLIC ${OPENMESH_INCLUDE_DIRS})
target_link_libraries(pipeline PUBLIC sg OpenMeshCore)
set_target_properties(pipeline PROPERTIES VERSION ${PROJECT_VERSION}
                                          SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS pipeline EXPORT HESTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/pipeline DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# For work in progress: folders named here (pipeline/stages/<name> and tests/pipeline/<name>)
# stay out of the build.
set(HES_SKIP_STAGES "" CACHE STRING "stage folders to leave out of the build, e.g. smooth;uv")
file(GLOB stage_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/stages/*)
foreach(dir ${stage_dirs})
  get_filename_component(part ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT part IN_LIST HES_SKIP_STAGES)
    add_subdirectory(${dir})
  endif()
endforeach()

# zlib reads the compressed MetaImages that ITK-SNAP writes.
find_package(ZLIB REQUIRED)
target_link_libraries(pipeline PRIVATE ZLIB::ZLIB)
target_compile_definitions(pipeline PRIVATE HES_HAVE_ZLIB)
add_subdirectory(phantom)

# The runner reads presets and writes run reports as JSON (header-only).
find_package(nlohmann_json REQUIRED)
target_link_libraries(pipeline PRIVATE nlohmann_json::nlohmann_json)

add_subdirectory(liver)
add_subdirectory(tools/hes-pipeline)
