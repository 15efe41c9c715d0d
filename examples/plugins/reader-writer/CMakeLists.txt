# Example reader/writer plugin: `.hesdemo`, a made-up text format small enough to read whole.
#
#   hesdemo 1
#   vertex X Y Z        (any number, before the triangles that use them)
#   triangle A B C      (0-based indices of vertices given above)
#
# Build it against an installed HES (PREFIX is where `cmake --install` put it) and use it:
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build
#   HES_PLUGIN_PATH=$PWD/build hes-conv --formats           # lists hesdemo, "loaded from ..."
#   HES_PLUGIN_PATH=$PWD/build hes-conv shape.hesdemo shape.osgt
#   HES_PLUGIN_PATH=$PWD/build hes-conv liver.stl liver.hesdemo
# Errors name the file, line and column: "bad.hesdemo:3:12: vertex index 1 out of range (1
# vertices so far)".
# tests/package/run-package-test.sh (ctest -R package_install) builds and runs it.
cmake_minimum_required(VERSION 3.25)
project(hesdemo_plugin LANGUAGES CXX)

find_package(HES REQUIRED)

# The installed headers must stay clean under a strict author's warnings.
add_compile_options(-Wall -Wextra -Wpedantic -Werror)

hes_add_plugin(hesdemo SOURCES DemoReaderWriter.cpp)
