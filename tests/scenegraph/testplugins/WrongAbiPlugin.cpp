// A plugin that claims another ABI version; the loader must refuse it before calling create.

#include <cstdlib>

#include "sg/io/Plugin.h"

extern "C" __attribute__((visibility("default"))) const HesPluginDescriptor*
hes_plugin_descriptor() {
  static const HesPluginDescriptor descriptor{HES_PLUGIN_ABI_VERSION + 41,
                                              HES_PLUGIN_READER_WRITER,
                                              "wrongabi",
                                              "wrongabi",
                                              "built against another HES",
                                              []() -> sg::Object* { std::abort(); }};
  return &descriptor;
}
