// lwv plugins [--json]: every plugin file found, loaded or not.
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands/command.hpp"
#include "render/plugins/plugin_host.hpp"

namespace lwv::cli {

namespace {

// For a loaded renderer: why it cannot run here (empty when it can). Asked through a fresh object.
std::string unavailableReason(const kernel::PluginHost& host, const kernel::PluginRecord& r) {
  if (!r.ok() || r.kind != lwv::PluginKind::Renderer) return {};
  try {
    return host.create<lwv::PluginKind::Renderer>(r.name)->unavailableReason();
  } catch (const std::exception& e) {
    return e.what();
  }
}

nlohmann::json toJson(const kernel::PluginRecord& r, const std::string& unavailable) {
  auto orNull = [](const std::string& s) { return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s); };
  return {{"file", r.file.string()},
          {"kind", r.kind ? nlohmann::json(lwv::toString(*r.kind)) : nlohmann::json(nullptr)},
          {"name", orNull(r.name)},
          {"version", orNull(r.version)},
          {"abi", orNull(r.abi)},
          {"description", orNull(r.description)},
          {"status", r.ok() ? "ok" : "error"},
          {"state", kernel::toString(r.state)},
          {"error", r.ok() ? nlohmann::json(nullptr) : nlohmann::json(r.error)},
          {"available", r.ok() && unavailable.empty()},
          {"unavailable", unavailable.empty() ? nlohmann::json(nullptr) : nlohmann::json(unavailable)}};
}

}  // namespace

Command addPluginsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("plugins", "List every plugin file found, loaded or not");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "One JSON document on stdout");
  return {cmd, [json] {
    kernel::PluginHost host;
    host.loadFrom(kernel::defaultPluginFolders());
    if (*json) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& r : host.records()) list.push_back(toJson(r, unavailableReason(host, r)));
      std::cout << nlohmann::json{{"plugins", list}}.dump() << "\n";
      return 0;
    }
    for (const auto& r : host.records()) {
      std::cout << std::left << std::setw(9) << (r.kind ? lwv::toString(*r.kind) : "?") << std::setw(14)
                << (r.name.empty() ? "?" : r.name) << std::setw(8) << (r.version.empty() ? "-" : r.version)
                << std::setw(10) << kernel::toString(r.state) << r.file.string();
      if (!r.ok()) std::cout << "\n         error: " << r.error;
      if (const auto why = unavailableReason(host, r); !why.empty()) std::cout << "\n         unavailable: " << why;
      std::cout << "\n";
    }
    if (host.records().empty()) std::cout << "no plugins found\n";
    return 0;
  }};
}

}  // namespace lwv::cli
