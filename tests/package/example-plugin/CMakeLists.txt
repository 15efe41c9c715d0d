# A plugin built out of tree against an installed HES, as a plugin author would build one:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<HES prefix> && cmake --build build
#   HES_PLUGIN_PATH=$PWD/build hes-conv shape.hesdemo shape.osgt
cmake_minimum_required(VERSION 3.25)
project(hesdemo_plugin LANGUAGES CXX)

find_package(HES REQUIRED)

# The installed headers must stay clean under a strict author's warnings.
add_compile_options(-Wall -Wextra -Wpedantic -Werror)

hes_add_plugin(hesdemo SOURCES DemoReaderWriter.cpp)

# A plugin that claims another ABI version, as one built against some other HES would: the
# loader must refuse it, naming the version. Built by hand, not through this HES's
# hes_add_plugin(), because such a plugin would not have been.
add_library(hesplugin_wrongabi MODULE WrongAbiPlugin.cpp)
target_link_libraries(hesplugin_wrongabi PRIVATE HES::sg)
set_target_properties(hesplugin_wrongabi PROPERTIES PREFIX "")
