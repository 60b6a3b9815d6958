// Each subcommand registers itself on the CLI11 app and returns the function that runs it.
// Runners throw lwv::kernel::InputError for bad input (exit 1); main() maps it to one line on
// stderr.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace lwv::cli {

using Runner = std::function<int()>;

struct Command {
  CLI::App* subcommand;
  Runner run;
};

Command addPluginsCommand(CLI::App& app);
Command addInfoCommand(CLI::App& app);
Command addPreprocessCommand(CLI::App& app);
Command addTopologyCommand(CLI::App& app);
Command addLabelsCommand(CLI::App& app);
Command addRelabelCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addApplyCommand(CLI::App& app);
Command addHistogram2dCommand(CLI::App& app);
Command addGalleryCommand(CLI::App& app);
Command addStyleCommand(CLI::App& app);
Command addBricksCommand(CLI::App& app);

}  // namespace lwv::cli
