# libFuzzer targets, one per `<name>_fuzz.cpp` whose plugin (hes_<name>_objects) or library
# (hes_<name>) exists, and
# metaimage_fuzz for libpipeline's MetaImage reader. Only in a clang build with HES_FUZZ
# (configured with HES_SANITIZE too, so ASan and UBSan watch every input). They run from
# scripts/run-fuzzers.sh, not from ctest: a fuzz run is timed, not a test.
if(NOT HES_FUZZ)
  return()
endif()

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(file_name ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${file_name})
  # The MetaImage reader is part of libpipeline, not a plugin.
  if(name STREQUAL "metaimage")
    set(fuzz_library pipeline)
  elseif(TARGET hes_${name}_objects)
    set(fuzz_library hes_${name}_objects)
  elseif(TARGET hes_${name})
    # A library of parsers rather than a plugin (hes_interact: scripts and kiosk configs).
    set(fuzz_library hes_${name})
  else()
    message(STATUS "fuzz_${name}: skipped, no plugin target hes_${name}_objects")
    continue()
  endif()
  add_executable(fuzz_${name} ${source})
  # -fsanitize=fuzzer brings libFuzzer's main; everything else is built with fuzzer-no-link.
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${fuzz_library} sg)
endforeach()
