# Example pipeline stage plugin: `dilate` grows a mask (LabelVolume -> LabelVolume) by a ball of
# `radius_mm`, measured in millimetres, so the ball follows the scan's own voxel spacing.
#
# Build it against an installed HES (PREFIX is where `cmake --install` put it) and use it:
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build
#   HES_PLUGIN_PATH=$PWD/build hes-pipeline stages            # lists dilate and its parameter
#   HES_PLUGIN_PATH=$PWD/build hes-pipeline run chain.json
# with a preset chain.json that puts it after a stage that makes a mask:
#   {"stages": [{"stage": "volume", "parameters": {"file": "scan.mha"}},
#               {"stage": "levelset", "parameters": {"seeds": "10,10,10", "lower": 100,
#                                                    "upper": 200}},
#               {"stage": "dilate", "parameters": {"radius_mm": 2}, "save": "grown.mha"}]}
# tests/package/run-package-test.sh (ctest -R package_install) builds and runs it.
cmake_minimum_required(VERSION 3.25)
project(hes_dilate_stage LANGUAGES CXX)

find_package(HES REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Werror)

# Stages use libpipeline's types (Stage, LabelVolume), so the plugin links HES::pipeline too.
hes_add_plugin(dilate_stage SOURCES DilateStage.cpp LIBRARIES HES::pipeline)
