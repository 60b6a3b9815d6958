#include "plugins/plugin_host.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <set>
#include <sstream>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "common/input_error.hpp"
#include "common/log.hpp"

#ifndef LWV_INSTALL_PLUGIN_DIR
#define LWV_INSTALL_PLUGIN_DIR ""
#endif

namespace lwv::kernel {

namespace fs = std::filesystem;

struct PluginHost::Loaded {
  std::shared_ptr<boost::dll::shared_library> library;
  const lwv::PluginDescriptor* descriptor = nullptr;
  std::size_t record = 0;
};

namespace {

constexpr const char* kEntrySymbol = "lwv_plugin";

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

// dlerror()'s reason why `file` cannot be loaded (without the file name it repeats), or empty.
// Boost.DLL's exception text wraps the same reason in much noise, so ask the loader directly.
std::string dlopenError(const fs::path& file) {
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle) {
    ::dlclose(handle);
    return {};
  }
  std::string why = ::dlerror();
  const std::string prefix = file.string() + ": ";
  if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
  return why;
}

}  // namespace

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
  auto fail = [&](const std::string& reason) -> const PluginRecord& {
    record.ok = false;
    record.error = reason;
    logger()->warn("plugin {}: {}; skipped", canonical.string(), reason);
    records_.push_back(std::move(record));
    return records_.back();
  };

  if (auto why = dlopenError(canonical); !why.empty()) return fail("not a loadable library: " + why);
  auto library = std::make_shared<boost::dll::shared_library>();
  try {
    library->load(canonical, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    return fail(std::string("not a loadable library (") + e.what() + ")");
  }
  if (!library->has(kEntrySymbol)) return fail("no 'lwv_plugin' entry: not an lwv plugin (declare it with LWV_PLUGIN)");

  const lwv::PluginDescriptor* d = nullptr;
  try {
    d = library->get_alias<lwv::PluginEntry>(kEntrySymbol)();
  } catch (const std::exception& e) {
    return fail(std::string("entry failed: ") + e.what());
  } catch (...) {
    return fail("entry failed with an unknown exception");
  }
  if (!d) return fail("entry returned no descriptor");
  record.abi = abiString(d->abiMajor, d->abiMinor);
  record.abiMinor = d->abiMinor;
  if (auto why = refuseAbi(*d); !why.empty()) return fail(why);  // unloads: nothing else was read
  if (auto why = refuseMetadata(*d); !why.empty()) return fail(why);
  record.kind = d->kind;
  record.name = d->name;
  record.version = d->version;
  record.description = d->description ? d->description : "";
  if (const PluginRecord* other = find(d->kind, record.name))
    return fail(std::string("another ") + lwv::toString(d->kind) + " plugin named '" + record.name +
                "' is already loaded from " + other->file.string());

  // Create one object now so a broken factory is reported at load, not at first use.
  try {
    void* probe = d->create();
    if (!probe) return fail("factory returned no object");
    destroyProbe(d->kind, probe);
  } catch (const std::exception& e) {
    return fail(std::string("factory threw: ") + e.what());
  } catch (...) {
    return fail("factory threw an unknown exception");
  }

  record.ok = true;
  records_.push_back(std::move(record));
  auto loaded = std::make_unique<Loaded>();
  loaded->library = std::move(library);
  loaded->descriptor = d;
  loaded->record = records_.size() - 1;
  loaded_.push_back(std::move(loaded));
  logger()->debug("plugin {}: loaded {} '{}'", canonical.string(), lwv::toString(d->kind), records_.back().name);
  return records_.back();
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
    if (r.ok && r.kind == kind) out.push_back(r.name);
  return out;
}

const PluginRecord* PluginHost::find(lwv::PluginKind kind, const std::string& name) const {
  for (const auto& r : records_)
    if (r.ok && r.kind == kind && r.name == name) return &r;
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
