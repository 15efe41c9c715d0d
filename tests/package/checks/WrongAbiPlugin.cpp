// A descriptor written by hand, as a plugin built against some other HES would carry, with an
// ABI version this HES does not have. The loader must refuse it before calling anything else.

#include "sg/io/Plugin.h"

extern "C" __attribute__((visibility("default"))) const HesPluginDescriptor*
hes_plugin_descriptor() {
  static const HesPluginDescriptor descriptor{999u,       HES_PLUGIN_READER_WRITER, "wrongabi",
                                              "wrongabi", "claims plugin ABI 999",  nullptr};
  return &descriptor;
}
