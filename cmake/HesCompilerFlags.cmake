# Warnings are errors everywhere; sanitizers and fuzzing are build options.
add_compile_options(-Wall -Wextra -Wpedantic -Werror -Wnon-virtual-dtor -Wshadow=local)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # -Wshadow=local is GCC's; clang spells it differently.
  add_compile_options(-Wno-unknown-warning-option)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  # GCC 12 at -O3 takes libstdc++'s own string copies for overlapping ones (GCC bug 105651):
  # with -Werror a Release build failed in five files on code with no overlap at all.
  add_compile_options(-Wno-restrict)
endif()
if(HES_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HES_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HES_FUZZ needs clang (libFuzzer)")
endif()
if(HES_FUZZ)
  # Coverage instrumentation for libFuzzer in all code; only the fuzz executables link its main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
