// The `lwv bench render` subcommand, registered under `lwv bench`.
#pragma once

#include "commands/command.hpp"

namespace lwv::cli {

/// Returns a runner that yields −1 when `bench render` was not the subcommand given.
Runner addBenchRender(CLI::App& bench);

}  // namespace lwv::cli
