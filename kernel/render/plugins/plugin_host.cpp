#include "render/plugins/plugin_host.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <set>
#include <sstream>

#include <boost/dll/runtime_symbol_info.hpp>

#include "core/common/input_error.hpp"
#include "core/common/log.hpp"
#include "render/plugins/shared_library.hpp"

#ifndef LWV_INSTALL_PLUGIN_DIR
#define LWV_INSTALL_PLUGIN_DIR ""
#endif

namespace lwv::kernel {

namespace fs = std::filesystem;

struct PluginHost::Loaded {
  std::shared_ptr<SharedLibrary> library;
  const lwv::PluginDescriptor* descriptor = nullptr;
  std::size_t record = 0;
};

namespace {

// The entry of plugins built against SDK ABI 1.3 or older: a Boost.DLL alias, that is an exported
// variable holding the entry function's address.
constexpr const char* kAliasedEntrySymbol = "lwv_plugin";

bool validKind(lwv::PluginKind k) {
  return k == lwv::PluginKind::Renderer || k == lwv::PluginKind::Tool || k == lwv::PluginKind::Gesture;
}

bool validName(const char* name) {
  if (!name || !*name || std::strlen(name) > 64) return false;
  for (const char* c = name; *c; ++c)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '-' || *c == '_')) return false;
  return true;
}

std::string abiString(std::uint32_t major, std::uint32_t minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

// The reason the host refuses a descriptor's stable prefix, or empty.
std::string refuseAbi(const lwv::PluginDescriptor& d) {
  const std::string host = abiString(LWV_SDK_ABI_MAJOR, LWV_SDK_ABI_MINOR);
  if (d.abiMajor != LWV_SDK_ABI_MAJOR || d.abiMinor > LWV_SDK_ABI_MINOR)
    return "built for SDK ABI " + abiString(d.abiMajor, d.abiMinor) + ", this lwv accepts " +
           std::to_string(LWV_SDK_ABI_MAJOR) + ".0 to " + host;
  if (!d.cxxAbi || std::strcmp(d.cxxAbi, LWV_CXX_ABI_TAG) != 0)
    return std::string("built with C++ library ABI '") + (d.cxxAbi ? d.cxxAbi : "(none)") + "', this lwv uses '" +
           LWV_CXX_ABI_TAG + "'";
  return {};
}

// The reason the rest of the descriptor is unusable, or empty.
std::string refuseMetadata(const lwv::PluginDescriptor& d) {
  if (!validKind(d.kind)) return "unknown plugin kind " + std::to_string(static_cast<std::uint32_t>(d.kind));
  if (!validName(d.name)) return "invalid plugin name (want 1-64 characters of [a-z0-9-_])";
  if (!d.version || !*d.version) return "no version";
  if (!d.create) return "no factory";
  return {};
}

}  // namespace

const char* toString(PluginState state) {
  switch (state) {
    case PluginState::Found: return "found";
    case PluginState::Opened: return "opened";
    case PluginState::Described: return "described";
    case PluginState::Accepted: return "accepted";
    case PluginState::Ready: return "ready";
  }
  return "unknown";
}

PluginHost::PluginHost() = default;
PluginHost::~PluginHost() = default;

const char* pluginSuffix() { return ".so"; }

void PluginHost::loadFrom(const std::vector<fs::path>& folders) {
  for (const auto& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder, ec))
      if (entry.path().extension() == pluginSuffix() && !entry.is_directory()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) loadFile(f);
  }
}

const PluginRecord& PluginHost::loadFile(const fs::path& file) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(file, ec);
  for (const auto& r : records_)
    if (r.file == canonical) return r;

  PluginRecord record;
  record.file = canonical;
  auto loaded = std::make_unique<Loaded>();
  if (const std::string why = check(record, *loaded); !why.empty()) {
    record.error = why;
    logger()->warn("plugin {}: {}; skipped", canonical.string(), why);
    records_.push_back(std::move(record));
    return records_.back();  // `loaded` closes the library: nothing it returned is kept
  }
  records_.push_back(std::move(record));
  loaded->record = records_.size() - 1;
  logger()->debug("plugin {}: loaded {} '{}'", canonical.string(), lwv::toString(*records_.back().kind), records_.back().name);
  loaded_.push_back(std::move(loaded));
  return records_.back();
}

std::string PluginHost::check(PluginRecord& record, Loaded& loaded) const {
  std::string reason;
  if (!(loaded.library = SharedLibrary::open(record.file, reason))) return "not a loadable library: " + reason;
  record.state = PluginState::Opened;
  if (auto why = describe(record, loaded); !why.empty()) return why;
  record.state = PluginState::Described;
  if (auto why = accept(record, *loaded.descriptor); !why.empty()) return why;
  record.state = PluginState::Accepted;
  if (auto why = probe(*loaded.descriptor); !why.empty()) return why;
  record.state = PluginState::Ready;
  return {};
}

std::string PluginHost::describe(PluginRecord& record, Loaded& loaded) const {
  lwv::PluginEntry* entry = nullptr;
  if (void* function = loaded.library->symbol(lwv::kPluginEntrySymbol)) {
    entry = reinterpret_cast<lwv::PluginEntry*>(function);
  } else if (void* alias = loaded.library->symbol(kAliasedEntrySymbol)) {
    entry = reinterpret_cast<lwv::PluginEntry*>(*static_cast<void* const*>(alias));
  }
  if (!entry) return "exports no lwv_plugin_entry: not an lwv plugin (declare it with LWV_PLUGIN)";
  try {
    loaded.descriptor = entry();
  } catch (const std::exception& e) {
    return std::string("entry failed: ") + e.what();
  } catch (...) {
    return "entry failed with an unknown exception";
  }
  if (!loaded.descriptor) return "entry returned no descriptor";
  record.abi = abiString(loaded.descriptor->abiMajor, loaded.descriptor->abiMinor);
  record.abiMinor = loaded.descriptor->abiMinor;
  return {};
}

std::string PluginHost::accept(PluginRecord& record, const lwv::PluginDescriptor& d) const {
  if (auto why = refuseAbi(d); !why.empty()) return why;  // nothing past the stable prefix was read
  if (auto why = refuseMetadata(d); !why.empty()) return why;
  record.kind = d.kind;
  record.name = d.name;
  record.version = d.version;
  record.description = d.description ? d.description : "";
  if (const PluginRecord* other = find(d.kind, record.name))
    return std::string("another ") + lwv::toString(d.kind) + " plugin named '" + record.name +
           "' is already loaded from " + other->file.string();
  return {};
}

// One object made now, so that a broken factory is reported at load, not at first use.
std::string PluginHost::probe(const lwv::PluginDescriptor& d) const {
  try {
    void* object = d.create();
    if (!object) return "factory returned no object";
    destroyProbe(d.kind, object);
  } catch (const std::exception& e) {
    return std::string("factory threw: ") + e.what();
  } catch (...) {
    return "factory threw an unknown exception";
  }
  return {};
}

void PluginHost::destroyProbe(lwv::PluginKind kind, void* object) const {
  switch (kind) {
    case lwv::PluginKind::Renderer: delete static_cast<lwv::Renderer*>(object); break;
    case lwv::PluginKind::Tool: delete static_cast<lwv::Tool*>(object); break;
    case lwv::PluginKind::Gesture: delete static_cast<lwv::GestureRecognizer*>(object); break;
  }
}

std::vector<std::string> PluginHost::names(lwv::PluginKind kind) const {
  std::vector<std::string> out;
  for (const auto& r : records_)
    if (r.ok() && r.kind == kind) out.push_back(r.name);
  return out;
}

const PluginRecord* PluginHost::find(lwv::PluginKind kind, const std::string& name) const {
  for (const auto& r : records_)
    if (r.ok() && r.kind == kind && r.name == name) return &r;
  return nullptr;
}

std::pair<void*, std::shared_ptr<void>> PluginHost::createRaw(lwv::PluginKind kind, const std::string& name) const {
  for (const auto& l : loaded_) {
    const PluginRecord& r = records_[l->record];
    if (r.kind != kind || r.name != name) continue;
    void* object = nullptr;
    try {
      object = l->descriptor->create();
    } catch (const std::exception& e) {
      throw InputError(std::string(lwv::toString(kind)) + " plugin '" + name + "'", std::string("factory threw: ") + e.what());
    } catch (...) {
      throw InputError(std::string(lwv::toString(kind)) + " plugin '" + name + "'", "factory threw");
    }
    if (!object) throw InputError(std::string(lwv::toString(kind)) + " plugin '" + name + "'", "factory returned no object");
    return {object, l->library};
  }
  std::string known;
  for (const auto& n : names(kind)) known += (known.empty() ? "" : ", ") + n;
  throw InputError(std::string(lwv::toString(kind)) + " plugin '" + name + "'",
                   "not found (available: " + (known.empty() ? std::string("none") : known) + ")");
}

std::vector<fs::path> defaultPluginFolders() {
  std::vector<fs::path> folders;
  std::error_code ec;
  const fs::path exe = boost::dll::program_location(ec);
  if (!ec) folders.push_back(exe.parent_path().parent_path() / "lib" / "lwv" / "plugins");
  if (*LWV_INSTALL_PLUGIN_DIR) folders.emplace_back(LWV_INSTALL_PLUGIN_DIR);
  if (const char* env = std::getenv("LWV_PLUGIN_PATH")) {
    std::stringstream list(env);
    std::string entry;
    while (std::getline(list, entry, ':'))
      if (!entry.empty()) folders.emplace_back(entry);
  }
  std::vector<fs::path> unique;
  std::set<fs::path> seen;
  for (const auto& f : folders)
    if (seen.insert(fs::weakly_canonical(f, ec)).second) unique.push_back(f);
  return unique;
}

}  // namespace lwv::kernel
