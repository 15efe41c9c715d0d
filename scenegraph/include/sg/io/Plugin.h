#pragma once

// The C boundary every HES plugin exports: one function returning a static descriptor. Kept in
// plain C types so the loader can read the ABI version of any plugin, even one built against
// another HES, before it touches anything else.

#include <cstdint>

namespace sg {
class Object;
}

#define HES_PLUGIN_ABI_VERSION 1u
#define HES_PLUGIN_ENTRY_SYMBOL "hes_plugin_descriptor"

extern "C" {

enum HesPluginKind : std::uint32_t {
  HES_PLUGIN_READER_WRITER = 1,
  HES_PLUGIN_STAGE = 2,
  HES_PLUGIN_DEVICE = 3,
};

struct HesPluginDescriptor {
  std::uint32_t abiVersion;  // first member, at a fixed offset across versions
  std::uint32_t kind;        // HesPluginKind
  const char* name;
  const char* handles;  // space-separated: extensions, a stage name or a device scheme
  const char* description;
  // A new object with a reference count of zero, or null if it could not be made. Must not throw.
  sg::Object* (*create)();
};

using HesPluginEntry = const HesPluginDescriptor* (*)();
}

// Defines the entry point of a plugin whose object is `Class` (default-constructible).
#define HES_PLUGIN(KIND, NAME, HANDLES, DESCRIPTION, Class)                             \
  extern "C" __attribute__((visibility("default"))) const HesPluginDescriptor*          \
  hes_plugin_descriptor() {                                                             \
    static const HesPluginDescriptor descriptor{                                        \
        HES_PLUGIN_ABI_VERSION, KIND, NAME, HANDLES, DESCRIPTION, []() -> sg::Object* { \
          try {                                                                         \
            return new Class();                                                         \
          } catch (...) {                                                               \
            return nullptr;                                                             \
          }                                                                             \
        }};                                                                             \
    return &descriptor;                                                                 \
  }
