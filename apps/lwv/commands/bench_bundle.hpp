// The `lwv bench bundle` subcommand, registered under `lwv bench`.
#pragma once

#include "commands/command.hpp"

namespace lwv::cli {

/// Returns a runner that yields −1 when `bench bundle` was not the subcommand given.
Runner addBenchBundle(CLI::App& bench);

}  // namespace lwv::cli
