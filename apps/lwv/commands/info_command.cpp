// lwv info VOLUME [volume flags] [--json]
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands/command.hpp"
#include "commands/volume_options.hpp"

namespace lwv::cli {

Command addInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print a volume's grid, type, spacing and value range");
  auto options = std::make_shared<VolumeOptions>();
  auto json = std::make_shared<bool>(false);
  options->addTo(*cmd);
  cmd->add_flag("--json", *json, "One JSON document on stdout");
  return {cmd, [options, json] {
    const kernel::Volume v = options->read();
    if (*json) {
      nlohmann::json out{{"dims", v.dims},
                         {"type", lwv::toString(v.type)},
                         {"spacing", v.spacing},
                         {"range", {v.minValue, v.maxValue}},
                         {"nonfinite", v.nonFinite}};
      std::cout << out.dump() << "\n";
    } else {
      std::cout << options->path << "\n"
                << "  dims      " << v.dims[0] << " x " << v.dims[1] << " x " << v.dims[2] << "\n"
                << "  type      " << lwv::toString(v.type) << "\n"
                << "  spacing   " << v.spacing[0] << " " << v.spacing[1] << " " << v.spacing[2] << "\n"
                << "  range     " << v.minValue << " .. " << v.maxValue << "\n"
                << "  nonfinite " << v.nonFinite << "\n";
    }
    return 0;
  }};
}

}  // namespace lwv::cli
