// Fuzzes the session parser: any text either parses to a session whose written form parses back
// to the same text (sessions round-trip: the studio saves what it replays), or raises InputError;
// nothing else may happen. Tools and gestures come from LWV_PLUGIN_PATH (scripts/fuzz-long.sh
// points it at the release build's plugins); without them tool and sketch entries are refused as
// unknown, and the rest of the grammar is still covered.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/common/input_error.hpp"
#include "render/plugins/plugin_host.hpp"
#include "session/session.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static lwv::kernel::PluginHost* host = [] {
    auto* h = new lwv::kernel::PluginHost;  // kept for the process: plugin objects outlive inputs
    h->loadFrom(lwv::kernel::defaultPluginFolders());
    return h;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  const lwv::Viewport view{64, 48};
  lwv::kernel::Session session;
  try {
    session = lwv::kernel::parseSession(text, "fuzz", *host, view);
  } catch (const lwv::kernel::InputError&) {
    return 0;
  }
  const std::string written = lwv::kernel::writeSession(session);
  try {
    if (lwv::kernel::writeSession(lwv::kernel::parseSession(written, "fuzz (written)", *host, view)) != written) std::abort();
  } catch (const lwv::kernel::InputError&) {
    std::abort();  // lwv wrote a session it cannot read back
  }
  return 0;
}
