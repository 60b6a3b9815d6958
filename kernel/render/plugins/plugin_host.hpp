// The plugin host: finds plugin libraries, opens each once, checks its ABI before anything else,
// and registers it by kind and name.
//
// A library that cannot be used — not a library, no entry, another ABI, a factory that throws —
// is logged once (file and reason) and recorded with the state it reached; the host goes on.
// Objects created through the host keep their library loaded for as long as they live.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <lwv/plugin.hpp>

namespace lwv::kernel {

/// How far the host got with a plugin file, in the order of its checks (after Qt Creator's
/// PluginSpec states). A refused file keeps the state it reached and the reason it went no further.
enum class PluginState {
  Found,      ///< a file in a plugin folder; the loader has not yet mapped it
  Opened,     ///< mapped, with its symbols bound; its entry not yet asked
  Described,  ///< its entry returned a descriptor; the ABI and metadata not yet checked
  Accepted,   ///< ABI, metadata and name accepted; its factory not yet tried
  Ready,      ///< one object made and destroyed: usable
};

/// "found", "opened", "described", "accepted", "ready".
const char* toString(PluginState state);

/// What the host knows of one plugin file, loaded or not.
struct PluginRecord {
  std::filesystem::path file;
  PluginState state = PluginState::Found;
  std::string error;  ///< the reason it went no further, empty when ready
  bool ok() const { return state == PluginState::Ready; }
  // Known once the descriptor could be read (empty otherwise):
  std::optional<lwv::PluginKind> kind;
  std::string name;
  std::string version;
  std::string description;
  std::string abi;    ///< "MAJOR.MINOR" of the plugin
  unsigned abiMinor = 0;  ///< what the plugin may be asked: interfaces grow at their end by minor
};

class PluginHost {
 public:
  PluginHost();
  ~PluginHost();
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;

  /// Loads every plugin file (*.so) in each folder, in name order; missing folders are skipped.
  void loadFrom(const std::vector<std::filesystem::path>& folders);

  /// Loads one file; returns its record (also kept in records()).
  const PluginRecord& loadFile(const std::filesystem::path& file);

  /// Every file seen, in load order.
  const std::vector<PluginRecord>& records() const { return records_; }

  /// Names of the usable plugins of a kind, in load order.
  std::vector<std::string> names(lwv::PluginKind kind) const;

  /// The record of a usable plugin, or nullptr.
  const PluginRecord* find(lwv::PluginKind kind, const std::string& name) const;

  /// A new object of the named plugin; throws InputError if there is none or its factory fails.
  /// The returned pointer keeps the plugin's library loaded.
  template <lwv::PluginKind K>
  std::shared_ptr<typename lwv::InterfaceOf<K>::type> create(const std::string& name) const {
    auto created = createRaw(K, name);  // (no structured binding: clang 14, the fuzz build's, cannot capture one)
    auto* typed = static_cast<typename lwv::InterfaceOf<K>::type*>(created.first);
    return std::shared_ptr<typename lwv::InterfaceOf<K>::type>(typed, [library = std::move(created.second)](auto* p) { delete p; });
  }

 private:
  struct Loaded;
  std::pair<void*, std::shared_ptr<void>> createRaw(lwv::PluginKind kind, const std::string& name) const;
  void destroyProbe(lwv::PluginKind kind, void* object) const;

  // The checks of loadFile, in order (check runs the others): each fills the record and moves it
  // on to the next state, or says why the file stops where it is.
  std::string check(PluginRecord& record, Loaded& loaded) const;
  std::string describe(PluginRecord& record, Loaded& loaded) const;
  std::string accept(PluginRecord& record, const lwv::PluginDescriptor& d) const;
  std::string probe(const lwv::PluginDescriptor& d) const;

  std::vector<PluginRecord> records_;
  std::vector<std::unique_ptr<Loaded>> loaded_;  // parallel to the usable records
};

/// The folders searched by default: the executable's ../lib/lwv/plugins (the build tree and the
/// install prefix share that layout), the compiled-in install folder, then each entry of
/// LWV_PLUGIN_PATH (':'-separated). Duplicates removed.
std::vector<std::filesystem::path> defaultPluginFolders();

/// The platform's suffix of plugin files: ".so" on Linux.
const char* pluginSuffix();

}  // namespace lwv::kernel
