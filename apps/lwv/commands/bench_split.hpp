// The `lwv bench split` subcommand, registered under `lwv bench`.
#pragma once

#include "commands/command.hpp"

namespace lwv::cli {

/// Returns a runner that yields −1 when `bench split` was not the subcommand given.
Runner addBenchSplit(CLI::App& bench);

}  // namespace lwv::cli
