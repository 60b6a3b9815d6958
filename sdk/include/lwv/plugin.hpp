// lwv SDK — declaring a plugin.
//
// Every plugin library exports exactly one entry, the plain C function `lwv_plugin_entry`,
// returning a pointer to a static PluginDescriptor: no library beyond the C++ standard one is
// needed to write or to load a plugin. The host reads the descriptor's stable prefix (ABI
// numbers, C++ library tag) before anything else and unloads a plugin it refuses; only then does
// it read the rest and call `create`. (Plugins built against SDK ABI 1.3 or older exported the
// same function through a Boost.DLL alias named `lwv_plugin`; the host still reads those.)
//
//   #include <lwv/plugin.hpp>
//   class Desaturate : public lwv::Tool { ... };
//   LWV_PLUGIN(lwv::PluginKind::Tool, Desaturate, "desaturate", "1.0.0", "Greys out features")
//
// Ownership: `create` returns a new object the host owns and deletes; the host keeps the library
// loaded until every object it created is destroyed.
#pragma once

#include <cstdint>

#include <type_traits>

#include <lwv/error.hpp>
#include <lwv/gesture.hpp>
#include <lwv/renderer.hpp>
#include <lwv/tool.hpp>
#include <lwv/version.hpp>

namespace lwv {

enum class PluginKind : std::uint32_t { Renderer = 1, Tool = 2, Gesture = 3 };

constexpr const char* toString(PluginKind k) noexcept {
  switch (k) {
    case PluginKind::Renderer: return "renderer";
    case PluginKind::Tool: return "tool";
    case PluginKind::Gesture: return "gesture";
  }
  return "unknown";
}

/// The interface each kind's `create` returns.
template <PluginKind K> struct InterfaceOf;
template <> struct InterfaceOf<PluginKind::Renderer> { using type = Renderer; };
template <> struct InterfaceOf<PluginKind::Tool> { using type = Tool; };
template <> struct InterfaceOf<PluginKind::Gesture> { using type = GestureRecognizer; };

struct PluginDescriptor {
  // Stable prefix: its layout never changes, whatever the ABI version.
  std::uint32_t abiMajor;
  std::uint32_t abiMinor;
  const char* cxxAbi;  ///< LWV_CXX_ABI_TAG of the plugin's build
  // Valid once the host accepted the ABI.
  PluginKind kind;
  const char* name;         ///< unique per kind, [a-z0-9-]+, e.g. "cpu", "colorize"
  const char* version;      ///< the plugin's own version, e.g. "1.2.0"
  const char* description;  ///< one line for people
  /// A new object of InterfaceOf<kind>::type, returned as that interface pointer cast to void*.
  /// May throw; the host catches.
  void* (*create)();
};

using PluginEntry = const PluginDescriptor*();

/// The name of the entry every plugin library exports.
inline constexpr const char* kPluginEntrySymbol = "lwv_plugin_entry";

}  // namespace lwv

#if defined(__GNUC__) || defined(__clang__)
#define LWV_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define LWV_PLUGIN_EXPORT
#endif

/// Exports FUNCTION, a `const lwv::PluginDescriptor* ()`, as the library's entry. LWV_PLUGIN
/// does this; use it directly only for a descriptor of your own making (the host's fixtures).
/// It also exports the entry the way SDK ABI 1.3 and older did (a variable `lwv_plugin` holding
/// its address, what Boost.DLL's alias emitted), so that an older host still finds it and then
/// names the ABI it cannot take instead of saying there is no entry.
#define LWV_PLUGIN_ENTRY(FUNCTION)                                                              \
  extern "C" LWV_PLUGIN_EXPORT const ::lwv::PluginDescriptor* lwv_plugin_entry() { return FUNCTION(); } \
  extern "C" LWV_PLUGIN_EXPORT const void* const lwv_plugin = reinterpret_cast<const void*>(&lwv_plugin_entry);

/// Declares the plugin of this library. Use once, at namespace scope, in one source file.
#define LWV_PLUGIN(KIND, CLASS, NAME, VERSION, DESCRIPTION)                                     \
  namespace lwv_plugin_detail {                                                                 \
  static_assert(std::is_base_of_v<::lwv::InterfaceOf<KIND>::type, CLASS>,                       \
                "LWV_PLUGIN: the class does not implement the interface of its kind");          \
  inline void* create() {                                                                       \
    return static_cast<::lwv::InterfaceOf<KIND>::type*>(new CLASS());                           \
  }                                                                                             \
  inline const ::lwv::PluginDescriptor descriptor{LWV_SDK_ABI_MAJOR, LWV_SDK_ABI_MINOR,         \
                                                  LWV_CXX_ABI_TAG,   KIND,                      \
                                                  NAME,              VERSION,                   \
                                                  DESCRIPTION,       &create};                  \
  inline const ::lwv::PluginDescriptor* entry() { return &descriptor; }                         \
  }                                                                                             \
  LWV_PLUGIN_ENTRY(lwv_plugin_detail::entry)
